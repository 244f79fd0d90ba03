#pragma once
// Cage and roller slip of a cylindrical roller bearing with a fixed outer ring (P3, docs/theory/slip.md): the cage
// speed from the loaded/unloaded-roller simplification (eq. 35-40), then each roller's speed over its orbit from the
// roller spin equation (eq. 3) with Dowson's EHL forces (eq. 16-27), the cage-pocket friction (eq. 41-46) and the
// cage-landing friction (eq. 34). Harris's model (no cage friction) is the baseline.
#include <optional>
#include <vector>

#include "rbsim/geometry/bearing_geometry.hpp"
#include "rbsim/slip/load_zone.hpp"
#include "rbsim/slip/shaft_loads.hpp"
#include "rbsim/traction/dowson.hpp"

namespace rbsim {

enum class SlipModel { combined, harris };
enum class SlipLoadDistribution { p3, balanced, sliced };
/// What turns the roller about its axis: Dowson's sliding traction (default), or P3 eq. 28-33's Newtonian film shear
/// at the supply viscosity.
enum class SpinMoments { dowson_traction, film_shear };

/// Bearing data of the slip model (SI).
struct SlipBearingData {
  int rollers = 0;
  double roller_diameter_m = 0.0, roller_length_m = 0.0, pitch_diameter_m = 0.0;
  double inner_raceway_diameter_m = 0.0;
  double modulus_Pa = 0.0; ///< P3's E' = E / (1 - sigma^2)
  double roller_mass_kg = 0.0, roller_inertia_kg_m2 = 0.0;
  double diametral_clearance_m = 0.0;
  CageGuidance guidance = CageGuidance::none;
  double land_diameter_m = 0.0, land_width_m = 0.0, land_radial_clearance_m = 0.0;
};

/// From a cylindrical-roller geometry (mass and inertia of solid steel rollers unless given).
SlipBearingData slip_bearing_data(const BearingGeometry& g);

struct SlipOptions {
  SlipModel model = SlipModel::combined;
  SlipLoadDistribution load_distribution = SlipLoadDistribution::balanced;
  SpinMoments spin_moments = SpinMoments::dowson_traction;
  int azimuth_steps = 360;                  ///< orbit integration steps (BDF2 in azimuth)
  bool rolling_resistance = true;           ///< Dowson's -9.2 G^-0.3 Ubar^0.7 term of eq. 16
  bool drag = true;                         ///< Dowson's hydrodynamic rolling force F_v (eq. 17)
  bool gravity = true;                      ///< roller weight in the radial and tangential balances
  std::optional<double> pocket_coefficient; ///< combined model: a fixed mu_cg instead of Bercea's eq. 42
  /// Limiting shear of the lubricant: the sliding traction saturates as Lambda Q tanh(F / (Lambda Q)); 0: none
  /// (Dowson's Newtonian traction with Barus viscosity, as P3).
  double limiting_shear_coefficient = 0.0;
};

struct SlipConditions {
  double inner_speed_rad_s = 0.0;
  double viscosity_Pa_s = 0.0;            ///< at the oil supply temperature
  double pressure_viscosity_per_Pa = 0.0; ///< at the oil supply temperature
  BearingRadialLoad load;
};

struct SlipResult {
  bool stationary = false; ///< inner ring at rest: no slip defined (reported as 0)
  double cage_speed_rad_s = 0.0, epicyclic_cage_speed_rad_s = 0.0, cage_slip = 0.0;
  double epicyclic_roller_speed_rad_s = 0.0;
  double roller_slip_min = 0.0, roller_slip_max = 0.0;
  double load_zone_half_angle_rad = 0.0, load_zone_centre_rad = 0.0; ///< centre: azimuth from the bottom
  double max_roller_load_N = 0.0;
  double loaded_pocket_force_N = 0.0, unloaded_pocket_force_N = 0.0; ///< (Q_cg)_l, (Q_cg)_u of eq. 36-38
  double land_friction_N = 0.0, pocket_friction_coefficient = 0.0;
  int cage_iterations = 0, orbits = 0;
  long rhs_evaluations = 0;       ///< roller spin equation evaluations over the orbit (cost diagnostic)
  double periodicity_error = 0.0; ///< |omega_r(end) - omega_r(start)| / epicyclic roller speed of the last orbit
  /// Per azimuth node (from the bottom, in the orbit direction).
  std::vector<double> azimuth_rad, roller_speed_rad_s, roller_slip, inner_load_N, outer_load_N, pocket_force_N,
      inner_traction_N, outer_traction_N;
};

class CrbSlipModel {
public:
  CrbSlipModel(const SlipBearingData& bearing, const SlipOptions& options);
  /// Solves one operating point; `loads` (inner-raceway loads from the load-zone centre) replaces P3's closed form.
  /// Reuses `out`'s storage: no allocation once `out` has been used with this model.
  void solve(const SlipConditions& at, SlipResult& out, const OrbitLoadTable* loads = nullptr);

private:
  struct Contacts;
  SlipBearingData b_;
  SlipOptions o_;
  double gamma_ = 0.0;
  std::vector<DowsonLineContact> inner_, outer_;
  std::vector<double> sin_, cos_; ///< of the azimuth nodes (fixed grid)
  double warm_[2] = {0.0, 0.0};   ///< last cage solution (s_c, s_l): the next solve starts there
  bool has_warm_ = false;
};

} // namespace rbsim
