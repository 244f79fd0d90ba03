// P0 sec. 4.3-5 by FEM (docs/validation.md, rows 38-40): the heat of the test condition in the field, and the film's
// effect (P0 Figure 13: the film's resistance raises the contact temperatures). Row 38 (65.9 degC at the outer
// raceway) is a known deviation (tests/validation/known_deviations.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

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

// The film as a gap layer (the default) against the meshed film bodies (docs/theory/fem.md, "Contact layers"): the
// same field within 0.5 % of the rise above the oil - at the path through the most loaded needle, the bodies' and
// surfaces' maxima and the contact films' peak - and the same heat ledger.
TEST(ValidationP0Fem, FilmLayersGiveTheFieldOfTheFilmBodies) {
  Case c = test::example_case("p0_needle_fem");
  c.fem.vtu = false;
  ASSERT_EQ(c.fem.film_model, "layer");
  const FemRun layer = *run_case(c).fem;
  c.fem.film_model = "body";
  const FemRun body = *run_case(c).fem;
  const double oil_K = c.operating.lubricant_temperature_K;
  const double rise = body.bodies.at("contact_films").max_K - oil_K, tolerance = 0.005 * rise;
  std::printf("rise %.2f K: films %.3f / %.3f K\n", rise, layer.bodies.at("contact_films").max_K,
              body.bodies.at("contact_films").max_K);
  for (const char* b : {"shaft", "needles", "outer_ring", "contact_films"})
    EXPECT_NEAR(layer.bodies.at(b).max_K, body.bodies.at(b).max_K, tolerance) << b;
  for (const char* s : {"shaft_surface", "needle_surface", "outer_raceway", "outer_surface"}) {
    EXPECT_NEAR(layer.surfaces.at(s).max_K, body.surfaces.at(s).max_K, tolerance) << s;
    EXPECT_NEAR(layer.surfaces.at(s).mean_K, body.surfaces.at(s).mean_K, tolerance) << s;
  }
  ASSERT_EQ(layer.path.size(), body.path.size());
  for (std::size_t k = 0; k < body.path.size(); ++k)
    EXPECT_NEAR(layer.path[k][1], body.path[k][1], tolerance) << "path point " << k;
  EXPECT_NEAR(layer.energy.heat_in_W, body.energy.heat_in_W, 1e-9 * body.energy.heat_in_W);
  EXPECT_NEAR(layer.energy.heat_out_W / layer.energy.heat_in_W, 1.0, 1e-9);
  EXPECT_LT(layer.nodes, body.nodes); // no 2 um bodies to resolve
}
