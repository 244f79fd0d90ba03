#pragma once
// Thermal resistance and convection library (docs/theory/thermal_correlations.md). Every correlation returns its
// value and, outside its validity range, a warning for the results.
#include <string>

namespace rbsim {

struct CorrelationResult {
  double value = 0.0;  ///< W/(m^2 K) for heat transfer coefficients, K/W for resistances
  std::string warning; ///< empty inside the validity range
};

/// P1 eq. 14: conduction through a ring (cylinder wall), R = ln(D/d) / (2 pi k B).
double ring_conduction_resistance(double D_m, double d_m, double conductivity, double width_m);

/// P1 eq. 15-16: forced oil convection in a bearing, k_a = 0.0986 [(n/nu)(1 +- D_w cos(alpha0)/d_m)]^0.5 k Pr^(1/3),
/// n in r/min (as P1 states), nu in m^2/s; '+' when the inner ring rotates.
CorrelationResult bearing_oil_convection(double n_rpm, double nu_m2_s, double ball_diameter_m, double contact_angle_rad,
                                         double pitch_diameter_m, double oil_conductivity, double prandtl,
                                         bool inner_ring_rotates);

/// P1 eq. 19 (pipe) with the wall areas pi d L: ln(Dp/dp)/(2 pi k L) + 1/(h_in pi dp L) + 1/(h_out pi Dp L).
double pipe_resistance(double Dp_m, double dp_m, double wall_conductivity, double length_m, double h_in, double h_out);
/// P1 eq. 20: tank wall, R = (1/h_in + b/k + 1/h_out) / A.
double tank_resistance(double h_in, double wall_thickness_m, double wall_conductivity, double h_out, double area_m2);
/// P1 eq. 18: R = R_t R_p / (R_t + R_p).
double parallel_resistance(double Ra, double Rb);

/// P0 eq. 20 (laminar flat plate, with D_x restored in Re): alpha = 0.332 (k/D_x) Pr^(1/3) (V_x D_x / nu)^(1/2).
CorrelationResult flat_plate_laminar(double velocity_m_s, double length_m, double conductivity, double nu_m2_s,
                                     double prandtl);

/// P2 Table 1 natural convection. Ra = g beta dT L^3 Pr / nu^2 at the film temperature.
CorrelationResult vertical_plate(double rayleigh, double prandtl); ///< Nu (laminar, Ra < 1e9)
CorrelationResult horizontal_plate_hot_up(double rayleigh);        ///< Nu = 0.54 Ra^0.25
CorrelationResult horizontal_plate_hot_down(double rayleigh);      ///< Nu = 0.27 Ra^0.25
/// P2: rotating cylinder, Nu = 0.11 [(0.5 Re^2 + Gr) Pr]^0.35 (mixed convection) and Nu = 0.33 Re^0.5.
CorrelationResult rotating_cylinder_mixed(double reynolds, double grashof, double prandtl);
CorrelationResult rotating_cylinder(double reynolds);
/// P2: rotating ball, Nu = 0.33 Re_D^0.5 Pr^0.4, Re_D = omega D^2 / nu.
CorrelationResult rotating_ball(double reynolds_D, double prandtl);

/// Linearised radiation coefficient h_r = eps sigma (Ts^2 + Ta^2)(Ts + Ta), exact for the given temperatures.
double radiation_coefficient(double emissivity, double Ts_K, double Ta_K);

/// Dry air at 1 atm: conductivity, kinematic viscosity (Sutherland), Prandtl, expansion 1/T (valid 250-400 K).
struct AirProperties {
  double conductivity, kinematic_viscosity, prandtl, expansion;
};
AirProperties air_properties(double T_K);

/// Rayleigh and Grashof numbers.
double grashof(double expansion, double dT_K, double length_m, double nu_m2_s);

} // namespace rbsim
