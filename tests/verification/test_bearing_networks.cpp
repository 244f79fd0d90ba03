// Builders of the generic bearing network (P0, P3 examples) and the geometry-based P1 resistances.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/thermal/bearing_network.hpp"
#include "rbsim/thermal/correlations.hpp"
#include "rbsim/thermal/p1_resistances.hpp"

using namespace rbsim;

namespace {
double node(const ThermalRunResult& t, const std::string& name) {
  for (std::size_t i = 0; i < t.names.size(); ++i)
    if (t.names[i] == name) return t.T_degC.back()[i];
  ADD_FAILURE() << "no node " << name;
  return 0.0;
}

P1RigGeometry p1_rig() {
  P1RigGeometry rig;
  rig.bearing_width_m = 0.035;
  rig.housing_outer_diameter_m = 0.3;
  rig.housing_width_m = 0.08;
  rig.spindle_diameter_m = 0.105;
  rig.spindle_bore_m = 0.06;
  rig.spindle_exposed_length_m = 0.3;
  rig.pipe_outer_diameter_m = 0.02;
  rig.pipe_inner_diameter_m = 0.016;
  rig.pipe_length_m = 4.0;
  rig.tank_wall_thickness_m = 0.003;
  return rig;
}
} // namespace

TEST(BearingNetwork, P0NeedleBearingWithoutHousingBalancesAndRunsHotterWithFilm) {
  Case c = test::example_case("p0_needle_bearing");
  const Results with_film = run_case(c);
  ASSERT_TRUE(with_film.thermal);
  const ThermalRunResult& t = *with_film.thermal;
  EXPECT_LT(t.energy_imbalance_relative, 1e-9);
  EXPECT_LT(t.coupling.back().max_change_K, 0.01);
  EXPECT_DOUBLE_EQ(node(t, "oil"), 40.0);
  for (const char* n : {"shaft_raceway", "elements", "outer_ring", "outer_ring_surface"}) EXPECT_GT(node(t, n), 40.0);
  // P0 sec. 4.3: with the oil-film conductance in the contacts the temperature difference across the bearing grows.
  c.thermal.bearing_network.contact_film = false;
  const Results dry = run_case(c);
  const double spread_film = std::abs(node(t, "outer_ring") - node(t, "elements"));
  const double spread_dry = std::abs(node(*dry.thermal, "outer_ring") - node(*dry.thermal, "elements"));
  EXPECT_GT(spread_film, spread_dry);
}

TEST(BearingNetwork, P3GearboxBearingBalancesAboveTheOil) {
  const Results r = run_case(test::example_case("p3_nu232"));
  ASSERT_TRUE(r.thermal);
  const ThermalRunResult& t = *r.thermal;
  EXPECT_LT(t.energy_imbalance_relative, 1e-9);
  EXPECT_LT(t.coupling.back().max_change_K, 0.01);
  EXPECT_DOUBLE_EQ(node(t, "oil"), 51.0);
  EXPECT_GT(node(t, "inner_ring"), node(t, "oil"));
  EXPECT_GT(node(t, "outer_ring"), node(t, "housing_surface"));
  EXPECT_GT(node(t, "housing_surface"), 30.0);
}

// The roller's strip constriction: the closed form (S(t) = int_0^t (t - u) ln cot u du, series below 0.1 rad,
// quadrature above) against the Fourier sum it comes from, summed directly over 4 million odd terms with the tail's
// mean (sin^2 -> 1/2); and its small-strip asymptote (1/pi)(ln(1/theta0) + 3/2).
TEST(BearingNetwork, StripConstrictionMatchesItsFourierSeries) {
  for (double theta0 : {0.003, 0.02, 0.0999, 0.1001, 0.3, 0.8, 1.2, 0.5 * constants::pi}) {
    double sum = 0.0;
    const int last = 8000001;
    for (int m = 1; m <= last; m += 2) {
      const double s = std::sin(m * theta0);
      sum += s * s / (static_cast<double>(m) * m * m);
    }
    sum += 0.5 * 0.5 / (2.0 * static_cast<double>(last + 1) * (last + 1)); // odd m > last: ~ 1/2 * int dm/(2 m^3)
    const double fourier = 2.0 / constants::pi * sum / (theta0 * theta0);
    EXPECT_NEAR(strip_constriction_resistance(theta0) / fourier, 1.0, 1e-9) << theta0;
  }
  EXPECT_NEAR(strip_constriction_resistance(1e-4), (std::log(1e4) + 1.5) / constants::pi, 1e-8);
  // Continuous where the series hands over to the quadrature.
  EXPECT_NEAR(strip_constriction_resistance(0.1 - 1e-12) / strip_constriction_resistance(0.1 + 1e-12), 1.0, 1e-10);
  EXPECT_THROW(strip_constriction_resistance(0.0), ModelError);
}

namespace {
/// A catalogue bearing in the generic steady network: VG 68 at 40 degC, inner ring at `rpm`, ambient 20 degC;
/// `bearing` and `thermal` are further lines of those tables, `losses` the [losses] table's.
Case network_case(const std::string& designation, const std::string& bearing, double rpm, double radial_N,
                  const std::string& losses, const std::string& thermal) {
  return load_case_string(
      "[case]\nname = \"n\"\nanalyses = [\"losses\", \"thermal\"]\n[bearing]\ndesignation = \"" + designation + "\"\n" +
          bearing +
          "[lubricant]\nname = \"ISO_VG_68\"\ntemperature = \"40 degC\"\n[operating]\n"
          "inner_ring_speed = \"" +
          std::to_string(rpm) + " rpm\"\nouter_ring_speed = \"0 rpm\"\nradial_load = \"" + std::to_string(radial_N) +
          " N\"\naxial_load = \"0 N\"\n[losses]\n" + losses +
          "[thermal]\nnetwork = \"bearing\"\nmode = \"steady\"\nambient_temperature = \"20 degC\"\n" + thermal,
      designation);
}
} // namespace

// A lightly loaded roller bearing without oil: its rollers' heat leaves through the contacts alone. With the slab
// conductance k (2 a l)/(D/2) of before, an NUP 226 under 1 kN at 1000 r/min ran its rollers to 2617 degC; the strip
// constriction keeps them within 50 K of the hotter ring.
TEST(BearingNetwork, LightlyLoadedRollersConductTheirHeatToTheRings) {
  const Case c = network_case("NUP 226", "radial_clearance = \"C3\"\n", 1000.0, 1000.0, "models = [\"palmgren\"]\n",
                              "housing = { outer_diameter = \"460 mm\", width = \"60 mm\" }\n"
                              "shaft = { diameter = \"130 mm\", exposed_length = \"390 mm\" }\n");
  const ThermalRunResult t = *run_case(c).thermal;
  const auto at = [&](const char* name) {
    for (std::size_t i = 0; i < t.names.size(); ++i)
      if (t.names[i] == name) return t.T_degC.back()[i];
    ADD_FAILURE() << name;
    return 0.0;
  };
  EXPECT_LT(at("elements") - std::max(at("inner_ring"), at("outer_ring")), 50.0) << at("elements");
  EXPECT_LT(std::abs(t.energy_imbalance_relative), 1e-9);
}

// 7 mW in a 6000 at 555 r/min: the Newton iteration reaches imbalances of 1e-13 W and changes of 3e-14 K, the
// round-off of temperatures near 293 K times the conductances. It stopped only at a floor of 1e-13 of the flows
// (|G dT|, here 1e-2 W), unreachable, and reported 200 iterations without convergence; the floor is now 1e-13 of
// the terms each balance sums (G T at both ends).
TEST(BearingNetwork, MilliwattsConvergeAtTheRoundOffOfTheTemperatures) {
  const Case c = network_case("6000", "radial_clearance = \"C3\"\ncage = { guidance = \"rolling_elements\" }\n", 555.0,
                              90.0, "models = [\"harris_six\"]\n",
                              "coupling = true\nhousing = { outer_diameter = \"52 mm\", width = \"12 mm\" }\n"
                              "shaft = { diameter = \"10 mm\", exposed_length = \"30 mm\" }\n");
  const Results r = run_case(c);
  EXPECT_LT(r.losses.front().total_W, 0.01);
  // 7.5e-8 of 7 mW: 5e-10 W, a temperature error of ~5e-9 K through the network's ~0.1 W/K.
  EXPECT_LT(std::abs(r.thermal->energy_imbalance_relative) * r.losses.front().total_W, 1e-9);
  EXPECT_GT(r.thermal->T_degC.back()[2], 20.0); // the inner ring above ambient
}

// Without a shaft path or oil the inner ring's heat could leave only through the rolling contacts: refused on
// thermal.shaft (an NJ 209 at 1000 r/min under 1 N ran its inner ring to 1022 degC before), accepted with either.
TEST(BearingNetwork, WithoutAShaftPathOrOilIsRefused) {
  const auto nj209 = [](const std::string& thermal) { return network_case("NJ 209", "", 1000.0, 1.0, "", thermal); };
  try {
    nj209("");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("thermal.shaft"), std::string::npos) << e.what();
  }
  EXPECT_THROW(nj209("shaft = { diameter = \"45 mm\" }\n"), InputError); // no path in it
  EXPECT_NO_THROW(nj209("shaft = { diameter = \"45 mm\", exposed_length = \"90 mm\" }\n"));
  EXPECT_NO_THROW(nj209("shaft = { diameter = \"45 mm\", to_ambient_resistance = \"2 K/W\" }\n"));
  EXPECT_NO_THROW(nj209("oil = { convection = \"flat_plate\" }\n"));
  // Where the network does not run ([thermal] only as the FEM's settings), nothing is required of it.
  EXPECT_NO_THROW(
      load_case_string("[case]\nname = \"n\"\nanalyses = [\"losses\"]\n[bearing]\ndesignation = \"NJ 209\"\n"
                       "[lubricant]\nname = \"ISO_VG_68\"\ntemperature = \"40 degC\"\n[operating]\n"
                       "inner_ring_speed = \"1000 rpm\"\nouter_ring_speed = \"0 rpm\"\nradial_load = \"1 "
                       "N\"\naxial_load = \"0 N\"\n[thermal]\nnetwork = "
                       "\"bearing\"\nmode = \"steady\"\nambient_temperature = \"20 degC\"\n",
                       "nj"));
}

TEST(BearingNetwork, NoHousingNeedsAnOuterDiameter) {
  Case c = test::example_case("p0_needle_bearing");
  c.bearing.outer_ring_diameter_m = 0.0;
  const QuasiStaticResult s = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  EXPECT_THROW((void)bearing_network(c.bearing, s, c.thermal.bearing_network, nullptr), InputError);
}

TEST(P1ResistancesFromGeometry, FollowTheirEquations) {
  const Case c = test::example_case("p1_split_inner_ring");
  const BearingGeometry& g = c.bearing;
  const P1Conditions at{16000.0 * constants::rpm_to_rad_per_s, 0.0, 333.15, 299.15, 9.3 / 60000.0, 0.12};
  std::vector<std::string> warnings;
  const P1Resistances R = p1_resistances_from_geometry(g, c.lubricant, p1_rig(), at, &warnings);
  const double k = g.ring_material.thermal_conductivity_W_per_mK, B = 0.035, pi = constants::pi;
  EXPECT_NEAR(R.Ri, std::log(g.inner_raceway_diameter_m() / 0.105) / (2.0 * pi * k * B), 1e-12); // P1 eq. 14
  EXPECT_NEAR(R.Re, std::log(0.185 / g.outer_raceway_diameter_m()) / (2.0 * pi * k * B), 1e-12);
  // P1 eq. 15-17: one coefficient (sign by the rotating ring) over each raceway's area.
  EXPECT_NEAR(R.Rer / R.Rir, g.inner_raceway_diameter_m() / g.outer_raceway_diameter_m(), 1e-12);
  for (double r : {R.Rh0, R.Rz0, R.Reh, R.Rzi, R.Rb, R.Rbr, R.Rr0}) EXPECT_GT(r, 0.0);
  // A faster spindle convects better: every oil and spindle resistance falls.
  P1Conditions fast = at;
  fast.inner_speed_rad_s *= 2.0;
  const P1Resistances F = p1_resistances_from_geometry(g, c.lubricant, p1_rig(), fast, nullptr);
  EXPECT_NEAR(F.Rir, R.Rir / std::sqrt(2.0), 1e-12);
  EXPECT_LT(F.Rz0, R.Rz0);
  EXPECT_DOUBLE_EQ(F.Ri, R.Ri);
}

TEST(P1ResistancesFromGeometry, CaseFileGeometryWithOverridesRuns) {
  std::string text = test::example_text("p1_split_inner_ring");
  const auto from = text.find("[thermal.resistances]"), to = text.find("[thermal.capacities]");
  ASSERT_NE(from, std::string::npos);
  text.replace(from, to - from, R"([thermal.resistances]
source = "geometry"
Rr0 = "0.114 K/W"

[thermal.rig]
bearing_width = "35 mm"
housing_outer_diameter = "300 mm"
housing_width = "80 mm"
spindle_diameter = "105 mm"
spindle_bore = "60 mm"
spindle_exposed_length = "300 mm"
pipe_outer_diameter = "20 mm"
pipe_inner_diameter = "16 mm"
pipe_length = "4 m"
tank_wall_thickness = "3 mm"

)");
  Case c = load_case_string(text);
  c.thermal.duration_s = 600.0;
  c.thermal.coupling = false;
  const Results r = run_case(c);
  ASSERT_TRUE(r.thermal && r.thermal->p1_resistances);
  EXPECT_DOUBLE_EQ(r.thermal->p1_resistances->Rr0, 0.114); // the override wins
  const P1Resistances computed =
      p1_resistances_from_geometry(c.bearing, c.lubricant, c.thermal.rig,
                                   {c.operating.inner_speed_rad_s, 0.0, c.thermal.initial_K, c.thermal.ambient_K,
                                    c.thermal.oil_flow_m3_per_s, c.thermal.tank_volume_m3},
                                   nullptr);
  EXPECT_DOUBLE_EQ(r.thermal->p1_resistances->Rir, computed.Rir);
  // A rig key missing or wrong is an input error naming it.
  const std::string broken = [&] {
    std::string t = text;
    t.replace(t.find("pipe_length = \"4 m\""), 19, "pipe_length = \"-4 m\"");
    return t;
  }();
  try {
    (void)load_case_string(broken);
    FAIL() << "negative pipe length accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("thermal.rig.pipe_length"), std::string::npos) << e.what();
  }
}
