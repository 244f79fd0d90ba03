// P0 sec. 4.3-5 by FEM (docs/validation.md, rows 38-40): the test condition's maximum temperature at the outer
// raceway (65.9 degC, ambient and oil at 40 degC) on the cross-section with Palmgren's heat spread over the contacts,
// and the film's effect (P0 Figure 13: the film's resistance raises the contact temperatures). Nothing was tuned to
// the 65.9 degC: the heat model, the convection correlations and the emissivity are those of the network example.
#include <gtest/gtest.h>

#include <algorithm>

#include "../test_support.hpp"
#include "rbsim/app/pipeline.hpp"

using namespace rbsim;

TEST(ValidationP0Fem, OuterRacewayMaximumAtTheTestCondition) {
  const Results r = run_case(test::example_case("p0_needle_fem"));
  ASSERT_TRUE(r.fem);
  const double T = r.fem->surfaces.at("outer_raceway").max_K - 273.15;
  EXPECT_NEAR((T - 40.0) / (65.9 - 40.0), 1.0, 0.10) << T; // the rise within 10 %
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
