// Operating map of the loss models (issue 15, item 4): every designation the catalogue knows, each with its estimated
// geometry and a cage carried by the balls, with every loss model that applies to it, over n d_m = 1e3 ... 1e6 mm/min
// x loads of 0.1 %, 2 % and 30 % of C x oil at 20 and 110 degC x an oil bath and grease. Every model must give a
// finite, positive power with non-negative parts; the power must rise with speed unless the model says it does not
// (the SKF model's starvation factor far out); and it must rise with load, except harris_six at n d_m = 1e6 where the
// balls' drag falls as their orbit slows under load (docs/validation.md map-8). The converged fraction is printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "../test_support.hpp"
#include "rbsim/catalogue/catalogue.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/life/ratings.hpp"
#include "rbsim/losses/losses.hpp"

using namespace rbsim;

namespace {
constexpr double speeds_ndm[] = {1e3, 1e4, 1e5, 3e5, 1e6}; // n d_m, mm/min
constexpr double load_shares[] = {0.001, 0.02, 0.3};       // of C

bool says_loss_falls_with_speed(const LossReport& r) {
  for (const std::string& w : r.warnings)
    if (w.find("below its own value at a lower speed") != std::string::npos) return true;
  return false;
}

/// Every part of the report finite and non-negative, the total positive.
bool physical(const LossReport& r) {
  if (!(std::isfinite(r.total_W) && r.total_W > 0.0 && std::isfinite(r.torque_Nm) && r.torque_Nm > 0.0)) return false;
  for (const auto* parts : {&r.by_source_W, &r.by_surface_W})
    for (const auto& [name, watts] : *parts)
      if (!(std::isfinite(watts) && watts >= 0.0)) return false;
  for (const auto* heats : {&r.element_inner_W, &r.element_outer_W})
    for (double watts : *heats)
      if (!(std::isfinite(watts) && watts >= 0.0)) return false;
  return true;
}

std::string case_text(const std::string& designation, bool ball, const char* lubrication, double oil_degC) {
  std::string text =
      "[case]\nname = \"m\"\nanalyses = [\"losses\"]\n[bearing]\ndesignation = \"" + designation + "\"\n";
  if (ball) text += "cage = { guidance = \"rolling_elements\" }\n";
  text += "[lubricant]\nname = \"ISO_VG_68\"\ntemperature = \"" + std::to_string(oil_degC) +
          " degC\"\n[operating]\ninner_ring_speed = \"1000 rpm\"\nouter_ring_speed = \"0 rpm\"\nradial_load = \"1 N\"\n"
          "axial_load = \"0 N\"\n[losses]\nlubrication = \"" +
          lubrication + "\"\n";
  if (std::string(lubrication) == "oil_bath") text += "skf_drag_VM = 0.0001\n";
  return text;
}
} // namespace

TEST(LossesMap, EveryModelIsPhysicalOverSpeedLoadOilAndLubrication) {
  int evaluations = 0, failures = 0, flagged = 0;
  for (const std::string& designation : catalogue_designations()) {
    const BearingType type = find_catalogue_bearing(designation, "d")->type;
    const bool angular = type == BearingType::angular_contact_ball;
    for (const char* lubrication : {"oil_bath", "grease"}) {
      for (double oil_degC : {20.0, 110.0}) {
        const Case base = load_case_string(case_text(designation, is_ball(type), lubrication, oil_degC), designation);
        const double C = basic_ratings(base.bearing).C_N, dm_mm = base.bearing.pitch_diameter_m * 1e3;
        std::map<std::pair<std::string, double>, double> at_lower_load; // (model, n d_m) -> power
        for (double share : load_shares) {
          std::map<std::string, double> at_lower_speed; // model -> power
          for (double ndm : speeds_ndm) {
            Case c = base;
            c.losses.models = applicable_loss_models(c.bearing, c.losses);
            c.operating.radial_load_N = share * C;
            c.operating.axial_load_N = angular ? share * C : 0.0;
            c.operating.inner_speed_rad_s = ndm / dm_mm * constants::rpm_to_rad_per_s;
            const std::string where = designation + " " + lubrication + " " + std::to_string(oil_degC) + " degC, " +
                                      std::to_string(share) + " C, n dm " + std::to_string(ndm);
            Results r;
            try {
              r = run_case(c);
            } catch (const std::exception& e) {
              ADD_FAILURE() << where << ": " << e.what();
              failures += static_cast<int>(c.losses.models.size());
              evaluations += static_cast<int>(c.losses.models.size());
              continue;
            }
            for (const LossReport& L : r.losses) {
              ++evaluations;
              bool ok = physical(L);
              const bool falls_said = says_loss_falls_with_speed(L);
              flagged += falls_said;
              if (at_lower_speed.count(L.model) && L.total_W < at_lower_speed[L.model] && !falls_said) ok = false;
              const auto load_key = std::make_pair(L.model, ndm);
              const bool load_rise_expected = L.model != "harris_six" || ndm < 1e6;
              if (load_rise_expected && at_lower_load.count(load_key) &&
                  L.total_W < at_lower_load[load_key] * (1.0 - 1e-12))
                ok = false;
              if (!ok) {
                ADD_FAILURE() << where << " " << L.model << ": " << L.total_W << " W (at the lower speed "
                              << at_lower_speed[L.model] << " W, at the lower load " << at_lower_load[load_key]
                              << " W)";
                ++failures;
              }
              at_lower_speed[L.model] = L.total_W;
              at_lower_load[load_key] = L.total_W;
            }
          }
        }
      }
    }
  }
  std::printf("losses map: %d model evaluations, %d failures, converged fraction %.6f; %d say the loss falls with "
              "speed\n",
              evaluations, failures, 1.0 - static_cast<double>(failures) / evaluations, flagged);
  EXPECT_EQ(failures, 0);
  EXPECT_GT(evaluations, 10000);
}
