#include "rbsim/thermal/correlations.hpp"

#include <cmath>
#include <sstream>

#include "rbsim/core/constants.hpp"

namespace rbsim {

namespace {
std::string outside(const char* name, const char* quantity, double value, double lo, double hi) {
  if (value >= lo && value <= hi) return {};
  std::ostringstream os;
  os << name << ": " << quantity << " = " << value << " is outside the validity range [" << lo << ", " << hi << "]";
  return os.str();
}
} // namespace

double ring_conduction_resistance(double D, double d, double k, double B) {
  return std::log(D / d) / (2.0 * constants::pi * k * B);
}

CorrelationResult bearing_oil_convection(double n, double nu, double Dw, double a0, double dm, double k, double Pr,
                                         bool inner) {
  const double sign = inner ? 1.0 : -1.0;
  CorrelationResult r;
  r.value = 0.0986 * std::sqrt(n / nu * (1.0 + sign * Dw * std::cos(a0) / dm)) * k * std::cbrt(Pr);
  r.warning = outside("bearing oil convection (P1 eq. 16)", "n [r/min]", n, 100.0, 3e4);
  return r;
}

double pipe_resistance(double Dp, double dp, double kp, double L, double h_in, double h_out) {
  const double pi = constants::pi;
  return std::log(Dp / dp) / (2.0 * pi * kp * L) + 1.0 / (h_in * pi * dp * L) + 1.0 / (h_out * pi * Dp * L);
}

double tank_resistance(double h_in, double b, double k, double h_out, double A) {
  return (1.0 / h_in + b / k + 1.0 / h_out) / A;
}

double parallel_resistance(double a, double b) { return a * b / (a + b); }

CorrelationResult flat_plate_laminar(double V, double L, double k, double nu, double Pr) {
  const double Re = V * L / nu;
  CorrelationResult r;
  r.value = 0.332 * k / L * std::cbrt(Pr) * std::sqrt(Re);
  r.warning = outside("laminar flat plate (P0 eq. 20)", "Re", Re, 1.0, 5e5);
  return r;
}

CorrelationResult vertical_plate(double Ra, double Pr) {
  CorrelationResult r;
  r.value = std::pow(Pr / (2.435 + 4.884 * std::sqrt(Pr) + 4.953 * Pr), 0.25) * std::pow(Ra, 0.25);
  r.warning = outside("vertical plate (P2 Table 1)", "Ra", Ra, 1e4, 1e9);
  return r;
}

CorrelationResult horizontal_plate_hot_up(double Ra) {
  CorrelationResult r;
  r.value = 0.54 * std::pow(Ra, 0.25);
  r.warning = outside("horizontal plate, hot face up (P2 Table 1)", "Ra", Ra, 1e4, 1e7);
  return r;
}

CorrelationResult horizontal_plate_hot_down(double Ra) {
  CorrelationResult r;
  r.value = 0.27 * std::pow(Ra, 0.25);
  r.warning = outside("horizontal plate, hot face down (P2 Table 1)", "Ra", Ra, 1e5, 1e10);
  return r;
}

CorrelationResult rotating_cylinder_mixed(double Re, double Gr, double Pr) {
  CorrelationResult r;
  r.value = 0.11 * std::pow((0.5 * Re * Re + Gr) * Pr, 0.35);
  r.warning = outside("rotating cylinder, mixed convection (P2 Table 1)", "Re", Re, 0.0, 5e4);
  return r;
}

CorrelationResult rotating_cylinder(double Re) {
  CorrelationResult r;
  r.value = 0.33 * std::sqrt(Re);
  r.warning = outside("rotating cylinder (P2 Table 1)", "Re", Re, 1e2, 5e5);
  return r;
}

CorrelationResult rotating_ball(double Re, double Pr) {
  CorrelationResult r;
  r.value = 0.33 * std::sqrt(Re) * std::pow(Pr, 0.4);
  r.warning = outside("rotating ball (P2 Table 1)", "Re_D", Re, 1e1, 1e6);
  return r;
}

double radiation_coefficient(double eps, double Ts, double Ta) {
  constexpr double sigma = 5.670374419e-8;
  return eps * sigma * (Ts * Ts + Ta * Ta) * (Ts + Ta);
}

AirProperties air_properties(double T) {
  // Sutherland viscosity (mu0 = 1.716e-5 Pa s at 273.15 K, S = 110.4 K), ideal gas at 101325 Pa,
  // conductivity k = 0.0241 (T/273.15)^0.81 W/(m K), Pr = mu c_p / k with c_p = 1006 J/(kg K).
  const double mu = 1.716e-5 * std::pow(T / 273.15, 1.5) * (273.15 + 110.4) / (T + 110.4);
  const double rho = 101325.0 / (287.05 * T);
  const double k = 0.0241 * std::pow(T / 273.15, 0.81);
  return {k, mu / rho, mu * 1006.0 / k, 1.0 / T};
}

double grashof(double beta, double dT, double L, double nu) {
  return constants::gravity_m_per_s2 * beta * std::abs(dT) * L * L * L / (nu * nu);
}

} // namespace rbsim
