#include "rbsim/dynamics/needle_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "rbsim/contact/hertz_line.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/materials/material.hpp"
#include "rbsim/traction/elastic_limit.hpp"

namespace rbsim {

namespace {
/// ADAMS' cubic step: 0 at x <= x0, 1 at x >= x1, smooth in between.
double step(double x, double x0, double x1) {
  if (x <= x0) return 0.0;
  if (x >= x1) return 1.0;
  const double s = (x - x0) / (x1 - x0);
  return s * s * (3.0 - 2.0 * s);
}
} // namespace

NeedleDynamicsModel::NeedleDynamicsModel(const BearingGeometry& g, const Lubricant& lub, const OperatingPoint& op,
                                         std::shared_ptr<const TractionModel> traction, const NeedleDynamicsOptions& o,
                                         const FilmOptions& film)
    : g_(g), o_(o), traction_(std::move(traction)), film_(film) {
  if (g.type != BearingType::needle_full_complement && g.type != BearingType::cylindrical_roller)
    throw InputError("bearing.type",
                     "the needle-bearing dynamics model needs a roller or needle bearing, not " + to_string(g.type));
  if (!(g.outer_ring_diameter_m > 0.0))
    throw InputError("bearing.outer_diameter", "the dynamics model needs the outer ring's diameter for its mass");
  layout_.needles = g.element_count;
  D_ = g.element_diameter_m;
  L_ = g.element_length_m;
  r_i_ = 0.5 * g.inner_raceway_diameter_m();
  r_o_ = 0.5 * g.outer_raceway_diameter_m();
  m_ = g.element_mass_kg();
  J_ = g.element_inertia_kg_m2();
  ring_mass_ = g.ring_material.density_kg_per_m3 * 0.25 * constants::pi *
               (g.outer_ring_diameter_m * g.outer_ring_diameter_m - 4.0 * r_o_ * r_o_) * L_;
  Ep_ = reduced_modulus(g.ring_material, g.element_material);
  const int n = std::max(1, g.slices);
  slice_stiffness_ = palmgren_stiffness_SI(L_ / n, Ep_);
  // Slices of equal crown drop (a symmetric profile pairs them, a flat middle shares one) are evaluated once and
  // counted with their multiplicity: half the powers in the right-hand side.
  for (int k = 0; k < n; ++k) {
    const double drop = g.crown_drop_m(-0.5 * L_ + (k + 0.5) * L_ / n, Ep_);
    const auto same = std::find_if(crown_.begin(), crown_.end(), [&](const CrownGroup& c) {
      return std::abs(c.drop_m - drop) <= 1e-12 * std::max(1e-9, std::abs(drop));
    });
    if (same != crown_.end())
      same->slices += 1.0;
    else
      crown_.push_back({drop, 1.0});
  }
  eta_ = lub.dynamic_viscosity_Pa_s(op.lubricant_temperature_K);
  alpha_ = lub.pressure_viscosity_per_Pa(op.lubricant_temperature_K);
  k_oil_ = lub.thermal_conductivity_W_per_mK;
  shaft_speed_ = op.inner_speed_rad_s;
  ring_speed_ = o.outer_ring_free ? 0.0 : op.outer_speed_rad_s;
  // The load pushes the shaft towards radial_load_angle relative to the ring: the ring the opposite way.
  const double F = o.outer_ring_free ? 0.0 : op.radial_load_N;
  load_x_ = -F * std::cos(op.radial_load_angle_rad);
  load_y_ = -F * std::sin(op.radial_load_angle_rad);
  // Distance-2 colouring of the needle cycle for the Jacobian (3 colours when Z is a multiple of 3).
  colours_ = layout_.needles;
  for (int c = 3; c < layout_.needles; ++c) {
    bool ok = true;
    for (int j = 0; j < layout_.needles && ok; ++j)
      for (int d = 1; d <= 2; ++d) ok = ok && (j % c) != (((j + d) % layout_.needles) % c);
    if (ok) {
      colours_ = c;
      break;
    }
  }
  jacobian_scale_ = absolute_tolerances();
  for (double& a : jacobian_scale_) a *= 1e3; // perturbations relative to the states' natural size
}

double NeedleDynamicsModel::palmgren_load(double approach, double* stiffness) const {
  // One power per slice: d^e = d * d^(e-1) and dQ/dd = e d^(e-1).
  double Q = 0.0, k = 0.0;
  for (const CrownGroup& c : crown_) {
    const double d = approach - c.drop_m;
    if (d <= 0.0) continue;
    const double root = c.slices * std::pow(d, palmgren_exponent - 1.0);
    Q += d * root;
    k += root;
  }
  *stiffness = palmgren_exponent * slice_stiffness_ * k;
  return slice_stiffness_ * Q;
}

NeedleDynamicsModel::Contact NeedleDynamicsModel::raceway_contact(double approach, double approach_rate,
                                                                  double u_raceway, double u_needle, double Rx,
                                                                  bool compute_traction) {
  Contact c;
  if (approach <= 0.0) return c;
  double k = 0.0;
  const double Q = palmgren_load(approach, &k);
  const double damping = 2.0 * o_.contact_damping_ratio * std::sqrt(k * m_);
  c.load = std::max(0.0, Q + damping * approach_rate);
  c.sliding = u_raceway - u_needle;
  c.entrainment = 0.5 * std::abs(u_raceway + u_needle);
  if (!compute_traction || c.load <= 0.0) return c;
  const HertzLineResult h = hertz_line(c.load / L_, Rx, Ep_);
  FilmInputs fi;
  fi.entrainment_speed_m_per_s = std::max(c.entrainment, 1e-6);
  fi.viscosity_Pa_s = eta_;
  fi.pressure_viscosity_per_Pa = alpha_;
  fi.reduced_modulus_Pa = Ep_;
  fi.Rx_m = Rx;
  fi.load_N = c.load;
  fi.length_m = L_;
  fi.half_width_m = h.half_width_m;
  fi.thermal_conductivity_W_per_mK = k_oil_;
  const FilmResult films = line_contact_film(fi, film_);
  c.film = films.central_m; // the shear acts across the central film
  c.film_min = films.minimum_m;
  TractionState s;
  s.sliding_speed_m_s = c.sliding;
  s.entrainment_speed_m_s = c.entrainment;
  s.max_pressure_Pa = h.max_pressure_Pa;
  s.mean_pressure_Pa = c.load / (2.0 * h.half_width_m * L_);
  s.film_m = c.film;
  s.lambda = film_parameter(c.film, g_.element_roughness_m, g_.inner_raceway_roughness_m);
  s.viscosity_Pa_s = eta_;
  s.pressure_viscosity_per_Pa = alpha_;
  s.reduced_modulus_Pa = Ep_;
  s.Rx_m = Rx;
  s.load_N = c.load;
  s.length_m = L_;
  // Elastic limit of the fluid (traction/elastic_limit): the film's shear over its transit through the band 2b.
  const double ke =
      film_shear_stiffness(o_.fluid_shear_modulus_Pa, 2.0 * h.half_width_m * L_, h.half_width_m, c.film, c.entrainment);
  c.traction = elastic_limited_traction_N(*traction_, s, c.load, ke);
  return c;
}

bool NeedleDynamicsModel::outer_contact(const double* s, const double* y, OuterContact& out) {
  const double half = 0.5 * D_;
  const double qx = s[0] - y[0], qy = s[1] - y[1], rho = std::hypot(qx, qy);
  const double mx = qx / rho, my = qy / rho, sx = -my, sy = mx;
  const double rel_r = (s[2] - y[2]) * mx + (s[3] - y[3]) * my, rel_t = (s[2] - y[2]) * sx + (s[3] - y[3]) * sy;
  const double phidot = rel_t / rho;
  const double approach = rho + half - r_o_;
  if (approach > 0.25 * D_ || !(rho > 0.0)) return false;
  const double u_race = (ring_speed_ - phidot) * r_o_, u_needle = rel_t + s[4] * half - phidot * r_o_;
  out.c = raceway_contact(approach, rel_r, u_race, u_needle, 0.5 * D_ * r_o_ / (r_o_ - half), o_.traction);
  // The force of the needle on the ring (the needle takes the opposite).
  out.fx = out.c.load * mx - out.c.traction * sx;
  out.fy = out.c.load * my - out.c.traction * sy;
  return true;
}

bool NeedleDynamicsModel::jacobian(double t, const double* y, const double* f, double* J, double* w1, double* w2) {
  const int n = layout_.size(), Z = layout_.needles, P = NeedleDynamicsLayout::per_needle;
  std::fill(J, J + static_cast<std::size_t>(n) * n, 0.0);
  const auto h_of = [&](int k) { return 1e-7 * std::max(std::abs(y[k]), jacobian_scale_[k]); };
  std::copy(y, y + n, w1);
  // Ring columns: one state at a time (they touch every row).
  for (int k = 0; k < NeedleDynamicsLayout::ring; ++k) {
    const double h = h_of(k);
    w1[k] = y[k] + h;
    if (!rhs(t, w1, w2)) return false;
    w1[k] = y[k];
    for (int i = 0; i < n; ++i) J[static_cast<std::size_t>(k) * n + i] = (w2[i] - f[i]) / h;
  }
  // Needle columns by colour: needles of one colour are at least three apart on the cycle, so each needle's rows
  // see at most one perturbed needle (itself or a neighbour). The ring rows, which see all of them, are formed from
  // the perturbed needle's own outer contact.
  for (int colour = 0; colour < colours_; ++colour)
    for (int st = 0; st < P; ++st) {
      for (int j = colour; j < Z; j += colours_) {
        const int k = NeedleDynamicsLayout::needle(j) + st;
        w1[k] = y[k] + h_of(k);
      }
      if (!rhs(t, w1, w2)) return false;
      for (int j = colour; j < Z; j += colours_) {
        const int k = NeedleDynamicsLayout::needle(j) + st;
        const double h = w1[k] - y[k];
        for (int nb : {j - 1, j, j + 1}) {
          const int m = (nb + Z) % Z, row0 = NeedleDynamicsLayout::needle(m);
          for (int r = 0; r < P; ++r) J[static_cast<std::size_t>(k) * n + row0 + r] = (w2[row0 + r] - f[row0 + r]) / h;
        }
        OuterContact base, moved;
        if (!outer_contact(y + NeedleDynamicsLayout::needle(j), y, base) ||
            !outer_contact(w1 + NeedleDynamicsLayout::needle(j), y, moved))
          return false;
        J[static_cast<std::size_t>(k) * n + 2] = (moved.fx - base.fx) / (h * ring_mass_);
        J[static_cast<std::size_t>(k) * n + 3] = (moved.fy - base.fy) / (h * ring_mass_);
      }
      for (int j = colour; j < Z; j += colours_) {
        const int k = NeedleDynamicsLayout::needle(j) + st;
        w1[k] = y[k];
      }
    }
  return true;
}

SparsityPattern NeedleDynamicsModel::jacobian_pattern() const {
  const int n = layout_.size(), Z = layout_.needles, P = NeedleDynamicsLayout::per_needle;
  SparsityPattern p;
  p.column_start.push_back(0);
  for (int k = 0; k < NeedleDynamicsLayout::ring; ++k) {
    for (int r = 0; r < n; ++r) p.row_index.push_back(r);
    p.column_start.push_back(static_cast<int>(p.row_index.size()));
  }
  std::vector<int> rows;
  for (int j = 0; j < Z; ++j)
    for (int st = 0; st < P; ++st) {
      rows = {2, 3};
      for (int nb : {j - 1, j, j + 1}) {
        const int row0 = NeedleDynamicsLayout::needle((nb + Z) % Z);
        for (int r = 0; r < P; ++r) rows.push_back(row0 + r);
      }
      std::sort(rows.begin(), rows.end());
      rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
      p.row_index.insert(p.row_index.end(), rows.begin(), rows.end());
      p.column_start.push_back(static_cast<int>(p.row_index.size()));
    }
  return p;
}

bool NeedleDynamicsModel::rhs(double /*t*/, const double* y, double* ydot) {
  const int Z = layout_.needles;
  const double U = y[2], V = y[3];
  double ring_fx = load_x_, ring_fy = load_y_, drive = 0.0;
  for (int k = 0; k < layout_.size(); ++k) ydot[k] = 0.0;
  const double half = 0.5 * D_;
  for (int j = 0; j < Z; ++j) {
    const double* s = y + NeedleDynamicsLayout::needle(j);
    double* d = ydot + NeedleDynamicsLayout::needle(j);
    const double x = s[0], yy = s[1], u = s[2], v = s[3], w = s[4];
    double fx = 0.0, fy = 0.0, torque = 0.0;
    // Shaft (inner raceway), centred at the origin.
    const double r = std::hypot(x, yy);
    if (!(r > 0.0)) return false;
    const double nx = x / r, ny = yy / r, tx = -ny, ty = nx;
    const double vr = u * nx + v * ny, vt = u * tx + v * ty, orbit = vt / r;
    {
      const double approach = r_i_ + half - r;
      if (approach > 0.25 * D_) return false;
      // Surface speeds relative to the contact point (which moves with the needle's orbit).
      const double u_race = (shaft_speed_ - orbit) * r_i_, u_needle = vt - w * half - orbit * r_i_;
      const Contact c = raceway_contact(approach, -vr, u_race, u_needle, 0.5 * D_ * r_i_ / (r_i_ + half), o_.traction);
      fx += c.load * nx + c.traction * tx;
      fy += c.load * ny + c.traction * ty;
      torque += -half * c.traction;
      if (record_ != nullptr) {
        record_->inner_sliding_power_W[j] = std::abs(c.traction * c.sliding);
        record_->raceway_sliding_power_W += record_->inner_sliding_power_W[j];
        record_->inner_load_N[j] = c.load;
        record_->inner_film_m[j] = c.film_min;
        record_->inner_sliding_m_s[j] = c.sliding;
        record_->inner_entrainment_m_s[j] = c.entrainment;
        record_->orbit_speed_rad_s[j] = orbit;
        record_->spin_rad_s[j] = w;
      }
    }
    // Outer raceway, centred at the ring's position, turning at ring_speed_.
    {
      OuterContact oc;
      if (!outer_contact(s, y, oc)) return false;
      fx -= oc.fx;
      fy -= oc.fy;
      torque += half * oc.c.traction;
      ring_fx += oc.fx;
      ring_fy += oc.fy;
      drive += oc.c.traction * r_o_; // torque the drive supplies to keep the ring at speed
      if (record_ != nullptr) {
        record_->outer_sliding_power_W[j] = std::abs(oc.c.traction * oc.c.sliding);
        record_->raceway_sliding_power_W += record_->outer_sliding_power_W[j];
        record_->outer_load_N[j] = oc.c.load;
        record_->outer_film_m[j] = oc.c.film_min;
        record_->outer_sliding_m_s[j] = oc.c.sliding;
        record_->outer_entrainment_m_s[j] = oc.c.entrainment;
      }
    }
    d[0] = u;
    d[1] = v;
    d[2] += fx / m_;
    d[3] += fy / m_;
    d[4] += torque / J_;
  }
  // Needle-needle contacts between neighbours (j, j+1), P0 eq. 8-10.
  const NeedleContactLaw& law = o_.needle_contact;
  for (int j = 0; j < Z; ++j) {
    const int k = (j + 1) % Z;
    const double* a = y + NeedleDynamicsLayout::needle(j);
    const double* b = y + NeedleDynamicsLayout::needle(k);
    const double ex0 = b[0] - a[0], ey0 = b[1] - a[1], dist = std::hypot(ex0, ey0);
    const double overlap = D_ - dist;
    double F = 0.0;
    if (overlap > 0.0) {
      const double ex = ex0 / dist, ey = ey0 / dist, sx = -ey, sy = ex;
      const double rate = -((b[2] - a[2]) * ex + (b[3] - a[3]) * ey);
      F = std::max(0.0, law.stiffness * std::pow(overlap, law.exponent) +
                            law.max_damping * step(overlap, 0.0, law.damping_depth) * rate);
      const double slip = (a[2] - b[2]) * sx + (a[3] - b[3]) * sy + (a[4] + b[4]) * 0.5 * D_;
      const double f = law.friction * F * std::tanh(slip / o_.friction_regularisation_m_s);
      double* da = ydot + NeedleDynamicsLayout::needle(j);
      double* db = ydot + NeedleDynamicsLayout::needle(k);
      da[2] += (-F * ex - f * sx) / m_;
      da[3] += (-F * ey - f * sy) / m_;
      da[4] += -0.5 * D_ * f / J_;
      db[2] += (F * ex + f * sx) / m_;
      db[3] += (F * ey + f * sy) / m_;
      db[4] += -0.5 * D_ * f / J_;
      if (record_ != nullptr) record_->needle_needle_power_W += std::abs(f * slip);
    }
    if (record_ != nullptr) record_->needle_needle_force_N[j] = F;
  }
  ydot[0] = U;
  ydot[1] = V;
  ydot[2] = ring_fx / ring_mass_;
  ydot[3] = ring_fy / ring_mass_;
  if (record_ != nullptr) {
    record_->ring_force_x_N = ring_fx - load_x_;
    record_->ring_force_y_N = ring_fy - load_y_;
    record_->drive_torque_Nm = drive;
  }
  for (int i = 0; i < layout_.size(); ++i)
    if (!std::isfinite(ydot[i])) return false;
  return true;
}

double NeedleDynamicsModel::energy(const double* y) const {
  double E = 0.5 * ring_mass_ * (y[2] * y[2] + y[3] * y[3]);
  const int Z = layout_.needles;
  const double half = 0.5 * D_;
  // Elastic energy of a Palmgren contact: sum over slices k_s d^(19/9) / (19/9).
  const auto elastic = [&](double approach) {
    double e = 0.0;
    for (const CrownGroup& c : crown_) {
      const double d = approach - c.drop_m;
      if (d > 0.0) e += c.slices * slice_stiffness_ * std::pow(d, palmgren_exponent + 1.0) / (palmgren_exponent + 1.0);
    }
    return e;
  };
  for (int j = 0; j < Z; ++j) {
    const double* s = y + NeedleDynamicsLayout::needle(j);
    E += 0.5 * m_ * (s[2] * s[2] + s[3] * s[3]) + 0.5 * J_ * s[4] * s[4];
    E += elastic(r_i_ + half - std::hypot(s[0], s[1]));
    E += elastic(std::hypot(s[0] - y[0], s[1] - y[1]) + half - r_o_);
    const double* b = y + NeedleDynamicsLayout::needle((j + 1) % Z);
    const double overlap = D_ - std::hypot(b[0] - s[0], b[1] - s[1]);
    const NeedleContactLaw& law = o_.needle_contact;
    if (overlap > 0.0) E += law.stiffness * std::pow(overlap, law.exponent + 1.0) / (law.exponent + 1.0);
  }
  return E;
}

std::vector<double> NeedleDynamicsModel::initial_state(const QuasiStaticResult& q) const {
  std::vector<double> y(layout_.size(), 0.0);
  const int Z = layout_.needles;
  if (static_cast<int>(q.elements.size()) != Z) throw ModelError("dynamics: the equilibrium has another element count");
  // The quasi-static model displaces the inner ring by (dy, dz) towards the load; here the shaft is fixed and the
  // ring moves the opposite way. The azimuth convention (element 0 at psi = 0 on +x) is the same.
  y[0] = -q.radial_displacement_y_m;
  y[1] = -q.radial_displacement_z_m;
  const double half = 0.5 * D_;
  for (int j = 0; j < Z; ++j) {
    const ElementReport& e = q.elements[j];
    double* s = y.data() + NeedleDynamicsLayout::needle(j);
    const int n = std::max(1, g_.slices);
    const auto approach = [&](const ContactReport& c) {
      return c.loaded ? palmgren_approach(c.load_N / n, L_ / n, Ep_) : 0.0;
    };
    const double c = std::cos(e.azimuth_rad), sn = std::sin(e.azimuth_rad);
    // Loaded needles from their shaft contact; the others resting on the outer raceway (centrifugal force).
    double px = 0.0, py = 0.0;
    if (e.inner.loaded) {
      const double r = r_i_ + half - approach(e.inner);
      px = r * c, py = r * sn;
    } else {
      const double rho = r_o_ - half + approach(e.outer);
      px = y[0] + rho * c, py = y[1] + rho * sn;
    }
    s[0] = px;
    s[1] = py;
    const double orbit = e.orbital_speed_rad_s, radius = std::hypot(px, py);
    s[2] = -orbit * py;
    s[3] = orbit * px;
    s[4] = (orbit * radius - shaft_speed_ * r_i_) / half; // pure rolling on the shaft raceway
  }
  return y;
}

void NeedleDynamicsModel::snapshot(const double* y, NeedleDynamicsSnapshot& out) {
  const int Z = layout_.needles;
  for (auto* v :
       {&out.inner_load_N, &out.outer_load_N, &out.inner_film_m, &out.outer_film_m, &out.needle_needle_force_N,
        &out.orbit_speed_rad_s, &out.spin_rad_s, &out.inner_sliding_m_s, &out.outer_sliding_m_s,
        &out.inner_entrainment_m_s, &out.outer_entrainment_m_s, &out.inner_sliding_power_W, &out.outer_sliding_power_W})
    v->assign(Z, 0.0);
  std::vector<double> ydot(layout_.size());
  out.raceway_sliding_power_W = out.needle_needle_power_W = 0.0;
  record_ = &out;
  rhs(0.0, y, ydot.data());
  record_ = nullptr;
}

NeedleDynamicsParameters NeedleDynamicsModel::parameters() const {
  NeedleDynamicsParameters p{D_, L_,   r_i_,   r_o_,         m_,          J_,      ring_mass_, Ep_, slice_stiffness_,
                             {}, eta_, alpha_, shaft_speed_, ring_speed_, load_x_, load_y_};
  for (const CrownGroup& c : crown_) p.crown_groups.emplace_back(c.drop_m, c.slices);
  return p;
}

std::string NeedleDynamicsModel::describe(const double* y) const {
  std::ostringstream os;
  os << "outer ring at (" << y[0] * 1e6 << ", " << y[1] * 1e6 << ") um";
  const double half = 0.5 * D_;
  double deepest = -1e9;
  int which = 0;
  for (int j = 0; j < layout_.needles; ++j) {
    const double* s = y + NeedleDynamicsLayout::needle(j);
    const double a = std::max(r_i_ + half - std::hypot(s[0], s[1]), std::hypot(s[0] - y[0], s[1] - y[1]) + half - r_o_);
    if (a > deepest) deepest = a, which = j;
  }
  os << ", deepest raceway approach " << deepest * 1e6 << " um at needle " << which;
  return os.str();
}

std::vector<double> NeedleDynamicsModel::absolute_tolerances() const {
  // Positions to 1 nm (contact deflections are ~1 um), speeds to 1 um/s, spins to 1e-3 rad/s.
  std::vector<double> a(layout_.size());
  a[0] = a[1] = 1e-9;
  a[2] = a[3] = 1e-6;
  for (int j = 0; j < layout_.needles; ++j) {
    double* s = a.data() + NeedleDynamicsLayout::needle(j);
    s[0] = s[1] = 1e-9;
    s[2] = s[3] = 1e-6;
    s[4] = 1e-3;
  }
  return a;
}

} // namespace rbsim
