// P2 (002_4fad206ea55eacca) rig, steady: losses iterated with the generic bearing + housing network
// (examples/p2_spindle_rig.toml). The comparison with the measured temperatures is reported in docs/validation.md;
// here the network's own invariants and P2's qualitative findings are checked.
#include <gtest/gtest.h>

#include "../test_support.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/thermal/bearing_network.hpp"

using namespace rbsim;

namespace {
Results rig_at(double rpm) {
  Case c = test::example_case("p2_spindle_rig");
  c.operating.inner_speed_rad_s = rpm * constants::rpm_to_rad_per_s;
  return run_case(c);
}
} // namespace

TEST(ValidationP2Network, ConvergesWithEnergyBalanceAndRisesWithSpeed) {
  double previous_housing = 0.0;
  for (double rpm : {500.0, 1000.0, 3000.0, 6000.0, 10000.0}) {
    const Results r = rig_at(rpm);
    ASSERT_TRUE(r.thermal);
    EXPECT_LT(r.thermal->coupling.back().max_change_K, 0.01) << rpm;
    EXPECT_LT(r.thermal->energy_imbalance_relative, 1e-9) << rpm;
    const auto& T = r.thermal->T_degC.back();
    const double housing = T[BearingNodes::housing], outer = T[BearingNodes::outer_ring];
    EXPECT_GT(housing, previous_housing) << rpm; // temperature rises with speed (P2 Fig. 8, 12)
    EXPECT_GE(outer, housing) << rpm;            // heat flows from the bearing out through the housing
    previous_housing = housing;
    // P2 sec. 3: the power falls from the first to the second iteration as the viscosity drops.
    EXPECT_LT(r.thermal->coupling[1].power_W, r.thermal->coupling[0].power_W) << rpm;
  }
}
