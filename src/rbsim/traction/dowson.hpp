#pragma once
// Dowson's semi-empirical EHL rolling and sliding forces of a roller-raceway line contact, P3 eq. 16-27
// (docs/theory/traction.md). P3's conventions: E' = E/(1 - sigma^2), R_n = (D/2)(1 + c_n gamma).
namespace rbsim {

struct DowsonContactInputs {
  double load_N = 0.0;         ///< Q_n, roller-raceway load
  double length_m = 0.0;       ///< L, roller effective length
  double radius_m = 0.0;       ///< R_n
  double modulus_Pa = 0.0;     ///< E' = E / (1 - sigma^2) (P3 convention)
  double viscosity_Pa_s = 0.0; ///< eta at the oil supply temperature
  double pressure_viscosity_per_Pa = 0.0;
  double entrainment_speed_m_s = 0.0; ///< U_n (P3 eq. 19-20)
  double sliding_speed_m_s = 0.0;     ///< V_n (P3 eq. 22-23), signed
};

struct DowsonContactForces {
  double traction_N = 0.0;        ///< F_n (eq. 16): -rolling resistance + sliding traction
  double rolling_force_N = 0.0;   ///< F_vn (eq. 17): hydrodynamic rolling (viscous) force
  double film_m = 0.0;            ///< h_n from eq. 27
  double traction_integral = 0.0; ///< I_n (eq. 24)
};

/// Traction integral I = 2 int_0^{4q} exp(G q sqrt(1 - (w/(4q))^2)) dw (eq. 24, Barus viscosity over the Hertz
/// pressure of the contact), by 48-point Gauss-Legendre quadrature.
double dowson_traction_integral(double G, double q);

/// Forces per P3 eq. 16-27. `c_n` = -1 for the inner, +1 for the outer raceway; gamma = D/d_m.
DowsonContactForces dowson_contact_forces(const DowsonContactInputs& in, double c_n, double gamma);

} // namespace rbsim
