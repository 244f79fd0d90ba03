#include "rbsim/losses/whole_bearing.hpp"

#include <algorithm>
#include <cmath>

#include "rbsim/core/constants.hpp"
#include "rbsim/core/database.hpp"
#include "rbsim/core/embedded_data.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/life/equivalent_load.hpp"
#include "rbsim/losses/static_capacity.hpp"

#include <fmt/format.h>

namespace rbsim {

namespace {
const toml::table& palmgren_data() {
  static const toml::table db =
      toml::parse(std::string_view(embedded::palmgren_toml), std::string_view("data/palmgren.toml"));
  return db;
}
const toml::table& skf_data() {
  static const toml::table db =
      toml::parse(std::string_view(embedded::skf_friction_toml), std::string_view("data/skf_friction.toml"));
  return db;
}
double number_at(const toml::table& t, std::string_view path) {
  const auto v = t.at_path(path).value<double>();
  if (!v) throw ModelError("data file entry '" + std::string(path) + "' is missing");
  return *v;
}

/// Radial and axial load of each row, from the element loads of the solved state.
void row_loads(const LossContext& c, double Fr[2], double Fa[2], double alpha[2]) {
  double fy[2] = {0, 0}, fz[2] = {0, 0}, wsum[2] = {0, 0};
  for (int r = 0; r < 2; ++r) Fa[r] = alpha[r] = 0.0;
  for (const ElementReport& e : c.state.elements) {
    for (const ContactReport* k : {&e.inner, &e.inner_second}) {
      const double radial = k->load_N * std::cos(k->contact_angle_rad);
      fy[e.row] += radial * std::cos(e.azimuth_rad);
      fz[e.row] += radial * std::sin(e.azimuth_rad);
      Fa[e.row] += k->load_N * std::sin(k->contact_angle_rad);
      alpha[e.row] += k->load_N * std::abs(k->contact_angle_rad);
      wsum[e.row] += k->load_N;
    }
  }
  for (int r = 0; r < 2; ++r) {
    Fr[r] = std::hypot(fy[r], fz[r]);
    alpha[r] = wsum[r] > 0.0 ? alpha[r] / wsum[r] : c.bearing.free_contact_angle_rad();
  }
}
} // namespace

double palmgren_viscous_moment_Nm(double f0, double nu_cSt, double n_rpm, double dm_m) {
  const double dm_mm = dm_m * 1e3;
  const double nun = std::max(nu_cSt * n_rpm, 2000.0);
  return 1e-7 * f0 * std::pow(nun, 2.0 / 3.0) * dm_mm * dm_mm * dm_mm * 1e-3;
}

double palmgren_f0(const LossContext& c) {
  if (c.options.palmgren_f0 > 0.0) return c.options.palmgren_f0;
  return number_at(palmgren_data(),
                   "f0." + to_string(c.bearing.type) + "." + std::string(to_string(c.options.lubrication)));
}

LossReport palmgren_losses(const LossContext& c) {
  LossReport r = c.empty_report("palmgren");
  const BearingGeometry& g = c.bearing;
  const double n = c.relative_speed_rpm(), w = c.relative_speed_rad_s();
  const double M0 = palmgren_viscous_moment_Nm(palmgren_f0(c), c.viscosity_cSt(), n, g.pitch_diameter_m) * g.rows();
  double Fr[2], Fa[2], alpha[2];
  row_loads(c, Fr, Fa, alpha);
  const double C0_row = c.options.static_load_rating_N > 0.0 ? c.options.static_load_rating_N / g.rows()
                                                             : static_load_rating_N(g) / g.rows();
  const std::string type = to_string(g.type);
  double M1 = 0.0;
  for (int row = 0; row < g.rows(); ++row) {
    double f1 = c.options.palmgren_f1, P1 = Fr[row];
    if (is_ball(g.type)) {
      if (f1 <= 0.0) {
        const double Fs = single_row_static_equivalent_load(g.type, alpha[row], Fr[row], Fa[row]);
        f1 = number_at(palmgren_data(), "f1." + type + ".z") *
             std::pow(std::max(Fs, 0.0) / C0_row, number_at(palmgren_data(), "f1." + type + ".y"));
      }
      // Harris: deep groove P1 = max(0.9 Fa cot(alpha) - 0.1 Fr, Fr); angular contact P1 = max(Fa - 0.1 Fr, Fr).
      const double a = std::max(alpha[row], 1e-3);
      P1 = g.type == BearingType::deep_groove_ball ? std::max(0.9 * Fa[row] / std::tan(a) - 0.1 * Fr[row], Fr[row])
                                                   : std::max(std::abs(Fa[row]) - 0.1 * Fr[row], Fr[row]);
    } else if (f1 <= 0.0) {
      f1 = number_at(palmgren_data(), "f1." + type + ".constant");
    }
    M1 += f1 * P1 * g.pitch_diameter_m;
  }
  r.add("viscous_M0", Surface::oil, M0 * std::abs(w));
  // Palmgren's f0 comes from tests at moderate speed; a warning (rbsim's threshold, docs/theory/losses.md) where a
  // user would read a kilowatt spindle loss as a prediction.
  const double ndm = n * g.pitch_diameter_m * 1e3;
  if (ndm > 5e5)
    r.warnings.push_back(fmt::format("n d_m = {:.3g} mm/min is beyond ~5e5, where Palmgren's tabulated f0 ({:g} for "
                                     "{} lubrication) is not established{}: treat M0 as an upper estimate",
                                     ndm, palmgren_f0(c), to_string(c.options.lubrication),
                                     c.options.lubrication == LubricationMethod::grease
                                         ? " (grease: f0 of a freshly greased bearing; a run-in fill churns less)"
                                         : ""));
  book_to_contacts_by_load(c, "load_M1", M1 * std::abs(w), r);
  r.finish(w);
  return r;
}

namespace {
const char* skf_table(BearingType t) {
  switch (t) {
  case BearingType::deep_groove_ball:
    return "deep_groove_ball";
  case BearingType::angular_contact_ball:
    return "angular_contact_ball";
  case BearingType::cylindrical_roller:
    return "cylindrical_roller";
  default:
    return nullptr;
  }
}

/// The series rows the data file holds for a type, for messages.
std::string skf_rows(const char* table) {
  std::string out;
  if (const toml::table* t = skf_data().at_path(std::string(table) + ".series").as_table())
    for (const auto& [k, v] : *t) out += (out.empty() ? "\"" : ", \"") + std::string(k.str()) + "\"";
  return out;
}
} // namespace

void check_skf_applicable(const BearingGeometry& g, const LossOptions& o) {
  const char* table = skf_table(g.type);
  if (table == nullptr)
    throw InputError("losses.models", "the SKF model's constants are transcribed for deep_groove_ball, "
                                      "angular_contact_ball and cylindrical_roller bearings, not " +
                                          to_string(g.type) + " (data/skf_friction.toml)");
  if (o.skf_series.empty())
    throw InputError("losses.skf_series", "required for the SKF model (the series as SKF's tables write it: " +
                                              skf_rows(table) + "; a catalogue designation sets it)");
  if (!skf_data().at_path(std::string(table) + ".series." + o.skf_series).is_table())
    throw InputError("losses.skf_series", "\"" + o.skf_series + "\" has no " + table +
                                              " constants in data/skf_friction.toml (transcribed: " + skf_rows(table) +
                                              ")");
  if (!(g.inner_ring_bore_m > 0.0)) throw InputError("bearing.bore_diameter", "required for the SKF model");
  if (!(g.outer_ring_diameter_m > 0.0)) throw InputError("bearing.outer_diameter", "required for the SKF model");
  if (o.lubrication == LubricationMethod::oil_bath && !o.skf_drag_VM_given)
    throw InputError("losses.skf_drag_VM",
                     "required with lubrication = \"oil_bath\": SKF's drag variable V_M, read off the catalogue's "
                     "diagram at the oil level H/d_m (0 leaves the drag out knowingly)");
  if (g.type == BearingType::cylindrical_roller && o.lubrication == LubricationMethod::oil_bath &&
      o.skf_drag_VM > 0.0 && !(g.width_m > 0.0))
    throw InputError("bearing.width", "required for the SKF oil-bath drag of a roller bearing (or a designation)");
}

LossReport skf_losses(const LossContext& c) {
  const BearingGeometry& g = c.bearing;
  check_skf_applicable(g, c.options);
  const toml::table& db = skf_data();
  const std::string table = skf_table(g.type);
  const std::string series = table + ".series." + c.options.skf_series;
  LossReport r = c.empty_report("skf");
  const auto constant = [&](const char* name) { return number_at(db, series + "." + name); };
  const double Kz = number_at(db, table + ".K_z");
  const double d = g.inner_ring_bore_m * 1e3, D = g.outer_ring_diameter_m * 1e3, dm = 0.5 * (d + D);
  const double n = c.relative_speed_rpm(), nu = c.viscosity_cSt(), w = c.relative_speed_rad_s();
  // Load-dependent variables G_rr, G_sl (N mm units of Table 2a), summed over the bearings of a pair.
  double Grr = 0.0, Gsl = 0.0;
  if (g.type == BearingType::deep_groove_ball) {
    const double R1 = constant("R1"), R2 = constant("R2"), S1 = constant("S1"), S2 = constant("S2");
    const double Fr = c.operating.radial_load_N, Fa = std::abs(c.operating.axial_load_N);
    if (Fa == 0.0) {
      Grr = R1 * std::pow(dm, 1.96) * std::pow(Fr, 0.54);
      Gsl = S1 * std::pow(dm, -0.26) * std::pow(Fr, 5.0 / 3.0);
    } else {
      const double C0 = c.options.static_load_rating_N > 0.0 ? c.options.static_load_rating_N : static_load_rating_N(g);
      const double alpha_F = 24.6 * std::pow(Fa / C0, 0.24) * constants::pi / 180.0;
      Grr = R1 * std::pow(dm, 1.96) * std::pow(Fr + R2 / std::sin(alpha_F) * Fa, 0.54);
      Gsl = S1 * std::pow(dm, -0.145) *
            std::cbrt(std::pow(Fr, 5.0) + S2 * std::pow(dm, 1.5) / std::sin(alpha_F) * std::pow(Fa, 4.0));
    }
  } else if (g.type == BearingType::angular_contact_ball) {
    // Each bearing of a pair with its own loads, preload included (the rows of the solved state).
    const double R1 = constant("R1"), R2 = constant("R2"), R3 = constant("R3");
    const double S1 = constant("S1"), S2 = constant("S2"), S3 = constant("S3");
    double Fr[2], Fa[2], alpha[2];
    row_loads(c, Fr, Fa, alpha);
    for (int row = 0; row < g.rows(); ++row) {
      const double Fg_rr = R3 * std::pow(dm, 4.0) * n * n, Fg_sl = S3 * std::pow(dm, 4.0) * n * n;
      Grr += R1 * std::pow(dm, 1.97) * std::pow(Fr[row] + Fg_rr + R2 * std::abs(Fa[row]), 0.54);
      Gsl += S1 * std::pow(dm, 0.26) *
             (std::pow(Fr[row] + Fg_sl, 4.0 / 3.0) + S2 * std::pow(std::abs(Fa[row]), 4.0 / 3.0));
    }
  } else {
    const double R1 = constant("R1"), S1 = constant("S1"), S2 = constant("S2");
    const double Fr = c.operating.radial_load_N, Fa = std::abs(c.operating.axial_load_N);
    Grr = R1 * std::pow(dm, 2.41) * std::pow(Fr, 0.31);
    Gsl = S1 * std::pow(dm, 0.9) * Fa + S2 * dm * Fr;
  }
  const double bearings = g.type == BearingType::angular_contact_ball ? g.rows() : 1.0;
  const double phi_ish = 1.0 / (1.0 + 1.84e-9 * std::pow(n * dm, 1.28) * std::pow(nu, 0.64));
  const bool oil =
      c.options.lubrication == LubricationMethod::oil_bath || c.options.lubrication == LubricationMethod::oil_jet;
  const double Krs = number_at(db, oil ? "factors.K_rs_low_oil_bath" : "factors.K_rs_grease");
  const double phi_rs = 1.0 / std::exp(Krs * nu * n * (d + D) * std::sqrt(Kz / (2.0 * (D - d))));
  const double phi_bl = 1.0 / std::exp(2.6e-8 * std::pow(n * nu, 1.4) * dm);
  const double mu_ehl = c.options.skf_mu_ehl > 0.0                  ? c.options.skf_mu_ehl
                        : g.type == BearingType::cylindrical_roller ? number_at(db, "cylindrical_roller.mu_ehl")
                                                                    : number_at(db, "factors.mu_ehl_mineral");
  const double mu_sl = phi_bl * number_at(db, "factors.mu_bl") + (1.0 - phi_bl) * mu_ehl;
  const double M_rr = phi_ish * phi_rs * Grr * std::pow(nu * n, 0.6) * 1e-3; // N mm -> N m
  const double M_sl = Gsl * mu_sl * 1e-3;
  // Oil-bath drag, the rolling-element term: balls 0.4 V_M K_ball d_m^5 n^2, K_ball = i_rw K_z (d + D)/(D - d) 1e-12;
  // rollers 4 V_M K_roll B d_m^4 n^2, K_roll = K_L K_z (d + D)/(D - d) 1e-12 (N mm; SKF 2013, "Drag losses").
  double M_drag = 0.0;
  if (c.options.lubrication == LubricationMethod::oil_bath && c.options.skf_drag_VM > 0.0) {
    const double VM = c.options.skf_drag_VM;
    if (is_ball(g.type)) {
      const double K_ball = bearings * Kz * (d + D) / (D - d) * 1e-12;
      M_drag = 0.4 * VM * K_ball * std::pow(dm, 5.0) * n * n * 1e-3;
    } else {
      const double K_roll = number_at(db, "cylindrical_roller.K_L") * Kz * (d + D) / (D - d) * 1e-12;
      M_drag = 4.0 * VM * K_roll * g.width_m * 1e3 * std::pow(dm, 4.0) * n * n * 1e-3;
    }
  }
  const double aw = std::abs(w);
  book_to_contacts_by_load(c, "rolling", M_rr * aw, r);
  book_to_contacts_by_load(c, "sliding", M_sl * aw, r);
  if (c.options.seal_torque_Nm > 0.0) r.add("seals", Surface::inner_raceway, c.options.seal_torque_Nm * aw);
  if (M_drag > 0.0) r.add("drag", Surface::oil, M_drag * aw);
  if (c.options.lubrication == LubricationMethod::oil_bath && !(c.options.skf_drag_VM > 0.0))
    r.warnings.push_back("SKF drag term left out (losses.skf_drag_VM = 0)");
  r.finish(w);
  return r;
}

} // namespace rbsim
