#include "rbsim/losses/whole_bearing.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "rbsim/core/constants.hpp"
#include "rbsim/core/database.hpp"
#include "rbsim/core/embedded_data.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/life/equivalent_load.hpp"
#include "rbsim/losses/static_capacity.hpp"

#include <boost/math/tools/minima.hpp>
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

namespace {
/// The SKF model's moments (N m) at relative speed n (r/min), the loads and viscosity held.
struct SkfMoments {
  double rolling_flooded = 0.0; ///< phi_ish G_rr (nu n)^0.6: without the starvation factor
  double rolling = 0.0;         ///< phi_ish phi_rs G_rr (nu n)^0.6
  double sliding = 0.0, drag = 0.0;
  double phi_ish = 1.0, phi_rs = 1.0;
  double total() const { return rolling + sliding + drag; }
};
} // namespace

LossReport skf_losses(const LossContext& c) {
  const BearingGeometry& g = c.bearing;
  check_skf_applicable(g, c.options);
  const toml::table& db = skf_data();
  const std::string table = skf_table(g.type);
  const std::string series = table + ".series." + c.options.skf_series;
  LossReport r = c.empty_report("skf");
  const auto constant = [&](const char* name) { return number_at(db, series + "." + name); };
  const bool angular = g.type == BearingType::angular_contact_ball;
  const double R1 = constant("R1"), S1 = constant("S1"), S2 = constant("S2");
  const double R2 = g.type == BearingType::cylindrical_roller ? 0.0 : constant("R2");
  const double R3 = angular ? constant("R3") : 0.0, S3 = angular ? constant("S3") : 0.0;
  const double Kz = number_at(db, table + ".K_z");
  const double d = g.inner_ring_bore_m * 1e3, D = g.outer_ring_diameter_m * 1e3, dm = 0.5 * (d + D);
  const double nu = c.viscosity_cSt(), w = c.relative_speed_rad_s();
  const bool oil =
      c.options.lubrication == LubricationMethod::oil_bath || c.options.lubrication == LubricationMethod::oil_jet;
  const double Krs = number_at(db, oil ? "factors.K_rs_low_oil_bath" : "factors.K_rs_grease");
  const double mu_bl = number_at(db, "factors.mu_bl");
  const double mu_ehl = c.options.skf_mu_ehl > 0.0                  ? c.options.skf_mu_ehl
                        : g.type == BearingType::cylindrical_roller ? number_at(db, "cylindrical_roller.mu_ehl")
                                                                    : number_at(db, "factors.mu_ehl_mineral");
  const double bearings = angular ? g.rows() : 1.0;
  // Oil-bath drag, the rolling-element term: balls 0.4 V_M K_ball d_m^5 n^2, K_ball = i_rw K_z (d + D)/(D - d) 1e-12;
  // rollers 4 V_M K_roll B d_m^4 n^2, K_roll = K_L K_z (d + D)/(D - d) 1e-12 (N mm; SKF 2013, "Drag losses").
  double drag_per_n2 = 0.0;
  if (c.options.lubrication == LubricationMethod::oil_bath && c.options.skf_drag_VM > 0.0) {
    const double VM = c.options.skf_drag_VM;
    if (is_ball(g.type))
      drag_per_n2 = 0.4 * VM * bearings * Kz * (d + D) / (D - d) * 1e-12 * std::pow(dm, 5.0) * 1e-3;
    else
      drag_per_n2 = 4.0 * VM * number_at(db, "cylindrical_roller.K_L") * Kz * (d + D) / (D - d) * 1e-12 * g.width_m *
                    1e3 * std::pow(dm, 4.0) * 1e-3;
  }
  // Loads: the case's for deep groove and cylindrical roller bearings; each bearing of an angular contact pair with
  // its own loads from the solved state, preload included (the rows of the state).
  const double Fr = c.operating.radial_load_N, Fa = std::abs(c.operating.axial_load_N);
  double row_Fr[2], row_Fa[2], row_alpha[2];
  if (angular) row_loads(c, row_Fr, row_Fa, row_alpha);
  double sin_alpha_F = 1.0;
  if (g.type == BearingType::deep_groove_ball && Fa > 0.0) {
    const double C0 = c.options.static_load_rating_N > 0.0 ? c.options.static_load_rating_N : static_load_rating_N(g);
    sin_alpha_F = std::sin(24.6 * std::pow(Fa / C0, 0.24) * constants::pi / 180.0);
  }
  // Load-dependent variables G_rr, G_sl (N mm units of Table 2a), summed over the bearings of a pair; only the
  // angular contact rows' centrifugal terms F_g = R3 d_m^4 n^2, S3 d_m^4 n^2 depend on the speed, so the other
  // types' are found once, not at every speed of the scan below.
  const auto load_variables = [&](double n) {
    double Grr = 0.0, Gsl = 0.0;
    if (g.type == BearingType::deep_groove_ball) {
      if (Fa == 0.0) {
        Grr = R1 * std::pow(dm, 1.96) * std::pow(Fr, 0.54);
        Gsl = S1 * std::pow(dm, -0.26) * std::pow(Fr, 5.0 / 3.0);
      } else {
        Grr = R1 * std::pow(dm, 1.96) * std::pow(Fr + R2 / sin_alpha_F * Fa, 0.54);
        Gsl = S1 * std::pow(dm, -0.145) *
              std::cbrt(std::pow(Fr, 5.0) + S2 * std::pow(dm, 1.5) / sin_alpha_F * std::pow(Fa, 4.0));
      }
    } else if (angular) {
      for (int row = 0; row < g.rows(); ++row) {
        const double Fg_rr = R3 * std::pow(dm, 4.0) * n * n, Fg_sl = S3 * std::pow(dm, 4.0) * n * n;
        Grr += R1 * std::pow(dm, 1.97) * std::pow(row_Fr[row] + Fg_rr + R2 * std::abs(row_Fa[row]), 0.54);
        Gsl += S1 * std::pow(dm, 0.26) *
               (std::pow(row_Fr[row] + Fg_sl, 4.0 / 3.0) + S2 * std::pow(std::abs(row_Fa[row]), 4.0 / 3.0));
      }
    } else {
      Grr = R1 * std::pow(dm, 2.41) * std::pow(Fr, 0.31);
      Gsl = S1 * std::pow(dm, 0.9) * Fa + S2 * dm * Fr;
    }
    return std::pair{Grr, Gsl};
  };
  const std::pair<double, double> fixed_G = angular ? std::pair{0.0, 0.0} : load_variables(0.0);
  const auto moments = [&](double n) {
    const auto [Grr, Gsl] = angular ? load_variables(n) : fixed_G;
    SkfMoments m;
    m.phi_ish = 1.0 / (1.0 + 1.84e-9 * std::pow(n * dm, 1.28) * std::pow(nu, 0.64));
    m.phi_rs = 1.0 / std::exp(Krs * nu * n * (d + D) * std::sqrt(Kz / (2.0 * (D - d))));
    const double phi_bl = 1.0 / std::exp(2.6e-8 * std::pow(n * nu, 1.4) * dm);
    const double mu_sl = phi_bl * mu_bl + (1.0 - phi_bl) * mu_ehl;
    m.rolling_flooded = m.phi_ish * Grr * std::pow(nu * n, 0.6) * 1e-3; // N mm -> N m
    m.rolling = m.phi_rs * m.rolling_flooded;
    m.sliding = Gsl * mu_sl * 1e-3;
    m.drag = drag_per_n2 * n * n;
    return m;
  };
  const SkfMoments m = moments(c.relative_speed_rpm());
  const double aw = std::abs(w);
  book_to_contacts_by_load(c, "rolling", m.rolling * aw, r);
  book_to_contacts_by_load(c, "sliding", m.sliding * aw, r);
  if (c.options.seal_torque_Nm > 0.0) r.add("seals", Surface::inner_raceway, c.options.seal_torque_Nm * aw);
  if (m.drag > 0.0) r.add("drag", Surface::oil, m.drag * aw);
  if (c.options.lubrication == LubricationMethod::oil_bath && !(c.options.skf_drag_VM > 0.0))
    r.warnings.push_back("SKF drag term left out (losses.skf_drag_VM = 0)");
  // phi_ish and phi_rs fall with speed, and far out the starvation factor's exponential outruns (nu n)^0.6: the
  // model's loss then falls as the bearing runs faster. That is SKF's kinematic-replenishment fit extrapolated, not
  // a measured trend. The highest power at lower speeds (loads and viscosity held) tells: a coarse log scan over 3
  // decades finds the best interval, Brent's method refines the maximum in it. Where it is above this speed's, say
  // so, with what the flooded bearing (phi_rs = 1) would lose.
  const double n = c.relative_speed_rpm();
  const auto power = [&](double speed) { return (moments(speed).total() + c.options.seal_torque_Nm) * speed; };
  const double here = power(n);
  constexpr int scan_points = 48;
  constexpr double decades = 3.0;
  double highest = here, at_speed = n;
  int best = 0; // scan index: speed n 10^(-decades i / scan_points)
  for (int i = 1; i <= scan_points && n > 0.0; ++i) {
    const double p = power(n * std::pow(10.0, -decades * i / scan_points));
    if (p > highest) highest = p, best = i;
  }
  if (n > 0.0) { // also at best = 0: a maximum can lie between the scan's first point and n
    const double step = decades / scan_points * std::log(10.0);
    const auto negative_power = [&](double ln_speed) { return -power(std::exp(ln_speed)); };
    const auto [ln_speed, negative] = boost::math::tools::brent_find_minima(
        negative_power, std::log(n) - (best + 1) * step, std::log(n) - std::max(best - 1, 0) * step, 40);
    at_speed = n * std::pow(10.0, -decades * best / scan_points);
    if (-negative > highest) highest = -negative, at_speed = std::exp(ln_speed);
  }
  if (highest > here * (1.0 + 1e-9))
    r.warnings.push_back(fmt::format(
        "SKF model: its loss here ({:.4g} W at {:.4g} r/min, nu = {:.3g} mm2/s) is below its own value at a lower "
        "speed ({:.4g} W at {:.4g} r/min): the starvation factor phi_rs = {:.3g} and the inlet-shear factor phi_ish = "
        "{:.3g} "
        "cut the rolling moment, SKF's replenishment fit far from where it was measured; with phi_rs = 1 (a flooded "
        "bearing) the loss would be {:.4g} W",
        here * constants::rpm_to_rad_per_s, n, nu, highest * constants::rpm_to_rad_per_s, at_speed, m.phi_rs, m.phi_ish,
        (m.total() - m.rolling + m.rolling_flooded + c.options.seal_torque_Nm) * aw));
  r.finish(w);
  return r;
}

} // namespace rbsim
