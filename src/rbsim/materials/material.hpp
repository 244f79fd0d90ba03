#pragma once
// Solid material properties and the compiled-in database (data/materials.toml).
#include <string>
#include <vector>

#include "rbsim/core/table_reader.hpp"

namespace rbsim {

struct Material {
  std::string name;
  double youngs_modulus_Pa = 0.0;
  double poisson_ratio = 0.0;
  double density_kg_per_m3 = 0.0;
  double thermal_conductivity_W_per_mK = 0.0;
  double specific_heat_J_per_kgK = 0.0;
  double thermal_expansion_per_K = 0.0;
  std::string source;
};

/// Reads a material from a table of properties (database entry or inline case-file table).
/// Inline tables may give only the elastic constants; the others default to those of `base` if given.
Material read_material(TableReader& reader, const std::string& name, const Material* base = nullptr);

/// Database lookup; throws InputError naming `key` (and the closest name) if `name` is unknown.
Material material_from_database(const std::string& name, const std::string& key);
std::vector<std::string> material_names();

/// Reduced modulus E' = 2 / ((1 - nu1^2)/E1 + (1 - nu2^2)/E2) (Hamrock's convention), Pa.
double reduced_modulus(const Material& a, const Material& b);

} // namespace rbsim
