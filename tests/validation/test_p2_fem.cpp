// P2 sec. 2.3-3 by FEM (docs/validation.md "P2 rig by FEM", rows 44-49): examples/p2_spindle_rig_fem.toml, the rig
// estimated (P2 gives no dimensions), P2's correlations on the named surfaces, losses iterated with the field. Nothing
// was tuned to P2's measurements: the loss coefficients are P2's fitted f_k and mu, the base oil (ISO VG 32) and the
// rig's dimensions are assumptions made before the comparison. The temperature checks allow 15 % of the measured rise
// above the 20 degC ambient (the contact sensor is good to 0.5 K, the pyrometer to 1.5 %); the comparisons outside
// it are known deviations (validation/known_deviations.cpp).
#include <gtest/gtest.h>

#include <string>

#include "../test_support.hpp"
#include "rbsim/app/pipeline.hpp"
#include "rbsim/core/errors.hpp"

using namespace rbsim;

TEST(ValidationP2Fem, CouplingConvergesWithTheHeatBalanced) {
  const FemRun f = test::p2_rig_at(1000.0);
  ASSERT_GE(f.iterations.size(), 2u);
  EXPECT_LT(f.iterations.back().max_change_K, 0.01);
  EXPECT_LT(f.energy_imbalance_relative, 1e-9);
  // The field's sources (its quadrature) carry the losses re-evaluated at the final temperatures, all of them, and
  // leave through its boundaries; warming thins the oil: the second step's power is lower.
  ASSERT_TRUE(f.final_state);
  const double final_W = heat_source(f.final_state->hot).losses.total_W;
  EXPECT_NEAR(f.energy.heat_in_W / final_W, 1.0, 1e-6);
  EXPECT_NEAR(f.energy.heat_out_W / f.energy.heat_in_W, 1.0, 1e-6);
  EXPECT_LT(f.iterations[1].power_W, f.iterations[0].power_W);
  // Heat flows from the contacts outwards: contact point > outer ring > housing > ambient.
  EXPECT_GT(test::fem_probe_degC(f, "contact_point"), test::fem_probe_degC(f, "outer_ring"));
  EXPECT_GT(test::fem_probe_degC(f, "outer_ring"), test::fem_probe_degC(f, "housing"));
  EXPECT_GT(test::fem_probe_degC(f, "housing"), 20.0);
}

TEST(ValidationP2Fem, HousingAt10000Rpm) { test::expect_p2_rise(test::p2_rig_at(10000.0), "housing", 41.5); }

TEST(ValidationP2Fem, ABoundaryOnASurfaceTheRigLacksIsAnInputError) {
  Case c = test::example_case("p2_spindle_rig_fem");
  c.fem.boundaries["balls_bore"] = c.fem.boundaries.at("balls_left"); // a name the layout allows but the mesh lacks
  try {
    run_case(c);
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fem.boundary.balls_bore"), std::string::npos) << e.what();
  }
}
