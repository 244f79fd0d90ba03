// Operating map of the generic bearing network with its coupling over the catalogue: every designation (its
// estimated geometry, C3 where clearance groups exist, a ball-carried cage) in a housing of twice its outside
// diameter and 1.5 times its width, on a shaft of its bore exposed over three bores, with every loss model that
// applies to it as the network's heat, at 2 % and 10 % of C x n d_m = 1e4, 1e5, 3e5, 6e5 mm/min, oil at 40 degC,
// ambient 20 degC, steady and coupled (viscosity and thermal clearance). Every point must converge with its energy
// balance closed and its hottest node not cooler at a higher speed (docs/validation.md map-9).
// Measured 2026-12-18: with the rollers' contacts as slabs of their width (before the strip constriction) 480 of the
// 13 088 points failed, 388 of them in a thermal runaway of rollers that could not shed their heat.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "../test_support.hpp"
#include "rbsim/catalogue/catalogue.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/life/ratings.hpp"
#include "rbsim/losses/losses.hpp"

using namespace rbsim;

namespace {

std::string mm(double metres) { return std::to_string(metres * 1e3) + " mm"; }

/// Runs the whole map; returns the failures' descriptions and counts the points.
std::vector<std::string> thermal_catalogue_map(int& points) {
  std::vector<std::string> failures;
  points = 0;
  for (const std::string& designation : catalogue_designations()) {
    const BearingType type = find_catalogue_bearing(designation, "d")->type;
    const bool angular = type == BearingType::angular_contact_ball;
    std::string text = "[bearing]\ndesignation = \"" + designation + "\"\n";
    if (is_ball(type)) text += "cage = { guidance = \"rolling_elements\" }\n";
    if (!angular) text += "radial_clearance = \"C3\"\n";
    text += "[lubricant]\nname = \"ISO_VG_68\"\ntemperature = \"40 degC\"\n[operating]\ninner_ring_speed = \"1000 "
            "rpm\"\nouter_ring_speed = \"0 rpm\"\nradial_load = \"1 N\"\naxial_load = \"" +
            std::string(angular ? "1 N" : "0 N") + "\"\n";
    const BearingGeometry g =
        load_case_string("[case]\nname = \"m\"\nanalyses = [\"losses\"]\n" + text, designation).bearing;
    text = "[case]\nname = \"m\"\nanalyses = [\"losses\", \"thermal\"]\n" + text;
    text += "[thermal]\nnetwork = \"bearing\"\nmode = \"steady\"\ncoupling = true\nambient_temperature = \"20 degC\"\n"
            "housing = { outer_diameter = \"" +
            mm(2.0 * g.outer_ring_diameter_m) + "\", width = \"" + mm(1.5 * g.width_m) +
            "\" }\nshaft = { diameter = \"" + mm(g.inner_ring_bore_m) + "\", exposed_length = \"" +
            mm(3.0 * g.inner_ring_bore_m) + "\" }\n";
    const Case base = load_case_string(text, designation);
    const double C = basic_ratings(base.bearing).C_N, dm_mm = base.bearing.pitch_diameter_m * 1e3;
    for (const std::string& model : applicable_loss_models(base.bearing, base.losses)) {
      for (double share : {0.02, 0.1}) {
        double previous = -1e300;
        for (double ndm : {1e4, 1e5, 3e5, 6e5}) {
          ++points;
          Case c = base;
          c.losses.models = {model};
          c.thermal.heat_model = model;
          c.operating.radial_load_N = share * C;
          c.operating.axial_load_N = angular ? share * C : 0.0;
          c.operating.inner_speed_rad_s = ndm / dm_mm * constants::rpm_to_rad_per_s;
          const std::string where =
              designation + " " + model + " " + std::to_string(share) + " C, n dm " + std::to_string(ndm) + ": ";
          try {
            const Results r = run_case(c);
            const std::vector<double>& T = r.thermal->T_degC.back();
            const double hottest = *std::max_element(T.begin(), T.end());
            // The balance closes to the network's round-off, 1e-13 of sum G T: up to 1.2e-8 of the heat at the
            // lowest speed, where the heat is milliwatts and the conductances those of a loaded bearing.
            const double imbalance = std::abs(r.thermal->energy_imbalance_relative);
            if (!std::isfinite(hottest) || !(imbalance < 1e-6) || hottest < previous - 1e-6)
              failures.push_back(where + "hottest " + std::to_string(hottest) + " degC after " +
                                 std::to_string(previous) + ", relative imbalance " + std::to_string(imbalance));
            previous = hottest;
          } catch (const std::exception& e) { failures.push_back(where + e.what()); }
        }
      }
    }
  }
  return failures;
}

} // namespace

TEST(ThermalCatalogueMap, ZeroFailures) {
  int points = 0;
  const std::vector<std::string> failures = thermal_catalogue_map(points);
  for (const std::string& f : failures) ADD_FAILURE() << f;
  std::printf("thermal catalogue map: %d points, %zu failures, converged fraction %.6f\n", points, failures.size(),
              1.0 - static_cast<double>(failures.size()) / points);
}

// Today: 4 failures, one point of the 315 cylindrical roller bearings (N, NU, NJ, NUP: 10 % of C at 85 r/min with
// Palmgren's heat). The coupling's clearance phase alternates between two states 0.075 K apart as a roller pair enters
// and leaves the load zone (the contact conductance starts at a finite value where the strip constriction's
// logarithm meets a first touch). Bound: no more, each such a coupling that does not settle by less than 0.1 K and
// says so, naming the coupling_tolerance that accepts the band (0.1 K converges this point).
TEST(ThermalCatalogueMap, FailuresBounded) {
  int points = 0;
  const std::vector<std::string> failures = thermal_catalogue_map(points);
  EXPECT_GT(points, 13000);
  EXPECT_LE(failures.size(), 4u);
  for (const std::string& f : failures) {
    const auto at = f.find("last temperature change ");
    ASSERT_NE(at, std::string::npos) << f;
    EXPECT_LT(std::stod(f.substr(at + 24)), 0.1) << f;
    EXPECT_NE(f.find(" 315 palmgren"), std::string::npos) << f;
    EXPECT_NE(f.find("without settling"), std::string::npos) << f; // the failure explains itself and its remedy
    EXPECT_NE(f.find("coupling_tolerance above"), std::string::npos) << f;
  }
}
