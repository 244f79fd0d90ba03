#pragma once
// Lubricant properties as functions of temperature (and pressure for viscosity).
// Models (docs/theory/lubricant.md): Walther / ASTM D341 viscosity through two points, linear density,
// Barus pressure-viscosity coefficient log-linear in temperature, Roelands as an option.
#include <string>
#include <vector>

#include "rbsim/core/table_reader.hpp"

namespace rbsim {

struct Lubricant {
  std::string name;
  // Walther constants: log10(log10(nu_cSt + 0.7)) = walther_a - walther_b * log10(T_K)
  double walther_a = 0.0;
  double walther_b = 0.0;
  double density_ref_kg_per_m3 = 0.0;    ///< at 15 degC
  double density_slope_kg_per_m3K = 0.0; ///< density falls by this per K
  // ln(alpha) linear in T through (T1, alpha1), (T2, alpha2); equal values give a constant alpha.
  double alpha_T1_K = 313.15, alpha1_per_Pa = 0.0;
  double alpha_T2_K = 373.15, alpha2_per_Pa = 0.0;
  double thermal_conductivity_W_per_mK = 0.0;
  double specific_heat_J_per_kgK = 0.0;
  std::string source;

  [[nodiscard]] double kinematic_viscosity_m2_per_s(double T_K) const;
  [[nodiscard]] double density_kg_per_m3(double T_K) const;
  [[nodiscard]] double dynamic_viscosity_Pa_s(double T_K) const;
  [[nodiscard]] double pressure_viscosity_per_Pa(double T_K) const;
  [[nodiscard]] double prandtl_number(double T_K) const;
  /// Temperature-viscosity coefficient beta = -d ln(eta)/dT, 1/K (used by thermal film corrections).
  [[nodiscard]] double temperature_viscosity_coefficient_per_K(double T_K) const;
};

/// Barus: eta(p) = eta0 exp(alpha p).
double barus_viscosity(double eta0_Pa_s, double alpha_per_Pa, double p_Pa);
/// Roelands: eta(p) = eta0 exp[(ln eta0 + 9.67)((1 + p/p0)^Z - 1)], p0 = 1.96e8 Pa, Z = alpha/(5.1e-9 (ln eta0
/// + 9.67)).
double roelands_viscosity(double eta0_Pa_s, double alpha_per_Pa, double p_Pa);

/// Builds a lubricant from a table of properties (database entry or inline case-file table).
Lubricant read_lubricant(TableReader& reader, const std::string& name);
Lubricant lubricant_from_database(const std::string& name, const std::string& key);
std::vector<std::string> lubricant_names();

} // namespace rbsim
