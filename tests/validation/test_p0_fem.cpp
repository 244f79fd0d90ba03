// P0 sec. 4.3-5 by FEM (docs/validation.md, rows 38-40): the heat of the test condition in the field, and the film's
// effect (P0 Figure 13: the film's resistance raises the contact temperatures). Row 38 (65.9 degC at the outer
// raceway) is a known deviation (tests/validation/known_deviations.cpp).
#include <gtest/gtest.h>

#include <algorithm>

#include "../test_support.hpp"
#include "rbsim/app/pipeline.hpp"

using namespace rbsim;

// Every watt of Palmgren's heat at the test condition (its viscous M0 included) reaches the field, placed at the
// contacts as the model books it, and leaves through the boundaries (row 38 itself is a known deviation since).
TEST(ValidationP0Fem, AllOfThePalmgrenHeatReachesTheField) {
  Case c = test::example_case("p0_needle_fem");
  c.fem.vtu = false;
  const Results r = run_case(c);
  ASSERT_TRUE(r.fem);
  const MechanicsAndLosses ml = heat_source(c);
  ASSERT_EQ(ml.losses.model, "palmgren");
  EXPECT_GT(ml.losses.by_source_W.at("viscous_M0"), 0.0);
  EXPECT_NEAR(r.fem->energy.heat_in_W / ml.losses.total_W, 1.0, 1e-6);
  EXPECT_NEAR(r.fem->energy.heat_out_W / r.fem->energy.heat_in_W, 1.0, 1e-6);
  EXPECT_LT(r.fem->energy_imbalance_relative, 1e-9);
}

TEST(ValidationP0Fem, FilmConductanceRaisesTheContactTemperatures) {
  Case c = test::example_case("p0_needle_fem");
  c.fem.vtu = false;
  const FemRun with = *run_case(c).fem;
  c.fem.film = false;
  const FemRun without = *run_case(c).fem;
  EXPECT_GT(with.bodies.at("contact_films").max_K, without.bodies.at("contact_films").max_K + 0.5);
  EXPECT_GT(with.surfaces.at("outer_raceway").max_K, without.surfaces.at("outer_raceway").max_K);
}
