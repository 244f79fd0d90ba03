#include "rbsim/mechanics/roller_bearing.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <sstream>

#include "rbsim/contact/hertz_line.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/core/newton.hpp"
#include "rbsim/mechanics/contact_report.hpp"
#include "rbsim/mechanics/ring_equilibrium.hpp"
#include "rbsim/mechanics/ring_expansion.hpp"

namespace rbsim {

namespace {

class RollerBearingModel {
public:
  RollerBearingModel(const BearingGeometry& g, const OperatingPoint& op, const QuasiStaticOptions& o) : g_(g) {
    const int Z = g.element_count;
    n_ = g.slices;
    slice_length_ = g.element_length_m / n_;
    const double Ep = reduced_modulus(g.ring_material, g.element_material);
    // ISO/TS 16281: each of the n laminae has 1/n of the whole roller's line-contact stiffness.
    slice_stiffness_ = lamina_stiffness_SI(g.element_length_m, n_, Ep);
    slice_x_.reserve(n_);
    crown_.reserve(n_);
    psi_.reserve(Z);
    cos_psi_.reserve(Z);
    sin_psi_.reserve(Z);
    for (int k = 0; k < n_; ++k) {
      const double x = -0.5 * g.element_length_m + (k + 0.5) * slice_length_;
      slice_x_.push_back(x);
      crown_.push_back(g.crown_drop_m(x, Ep));
    }
    flat_profile_ = std::all_of(crown_.begin(), crown_.end(), [&](double c) { return c == crown_.front(); });
    for (const double x : slice_x_) {
      sum_x_ += x;
      sum_x2_ += x * x;
      max_abs_x_ = std::max(max_abs_x_, std::abs(x));
    }
    for (int j = 0; j < Z; ++j) {
      psi_.push_back(2.0 * constants::pi * j / Z);
      cos_psi_.push_back(std::cos(psi_.back()));
      sin_psi_.push_back(std::sin(psi_.back()));
    }
    v_.assign(Z, 0.0);
    dv_du_.assign(Z, {0.0, 0.0, 0.0, 0.0});
    roller_uniform_.assign(Z, 0);
    roller_inner_.assign(Z, SliceLoad{});
    roller_outer_.assign(Z, SliceLoad{});
    qi_.assign(static_cast<std::size_t>(Z) * n_, 0.0);
    qo_.assign(static_cast<std::size_t>(Z) * n_, 0.0);
    di_.assign(n_, 0.0);
    dqi_.assign(n_, 0.0);
    dqo_.assign(n_, 0.0);
    kin_ = roller_kinematics(op.inner_speed_rad_s, op.outer_speed_rad_s, g.element_diameter_m, g.pitch_diameter_m);
    if (o.centrifugal)
      centrifugal_ = g.element_mass_kg() * kin_.cage_speed_rad_s * kin_.cage_speed_rad_s * 0.5 * g.pitch_diameter_m;
    // Rotating ring expansion (P2 extended model).
    const RingExpansions expansion = ring_expansions(g, op.inner_speed_rad_s, op.outer_speed_rad_s, o.ring_expansion);
    inner_expansion_ = expansion.inner_m;
    outer_expansion_ = expansion.outer_m;
    // Clearance shared by the two contacts of a roller; the ring expansions close (inner) or open (outer) it.
    gap_ = 0.25 * g.radial_clearance_m;
  }

  void set_force_scale(double s) { force_scale_ = s; }
  /// Forget the rollers' last radial positions (a new start of the ring's equilibrium).
  void reset_rollers() {
    std::fill(v_.begin(), v_.end(), 0.0);
    have_prediction_ = false;
  }
  [[nodiscard]] double slice_stiffness() const { return slice_stiffness_; }
  [[nodiscard]] double slice_length() const { return slice_length_; }
  [[nodiscard]] int slices() const { return n_; }
  [[nodiscard]] double centrifugal() const { return centrifugal_; }
  [[nodiscard]] const RollerKinematics& kinematics() const { return kin_; }
  [[nodiscard]] const double* inner_loads(int j) const { return &qi_[static_cast<std::size_t>(j) * n_]; }
  [[nodiscard]] const double* outer_loads(int j) const { return &qo_[static_cast<std::size_t>(j) * n_]; }
  [[nodiscard]] double azimuth(int j) const { return psi_[j]; }
  [[nodiscard]] double inner_expansion() const { return inner_expansion_; }
  [[nodiscard]] double outer_expansion() const { return outer_expansion_; }

  /// Reaction of the rollers on the inner ring (Fy, Fz, My, Mz) for x = (dy, dz, ty, tz), and optionally its
  /// Jacobian by static condensation of each roller's radial DOF:
  ///   dR/du = -sum_k q'_k g_k (g_k - dv/du)^T,  dv/du = (sum_k q'_k g_k) / (dh/dv),  g_k = d(d_k)/du.
  ///
  /// Each roller starts from its last position moved to first order with the ring, v + (dv/du) du, dv/du from the
  /// last condensation (so that its Newton starts within round-off of the answer where the ring's step is small).
  /// A roller whose slices all have the same approach (no tilt, a flat profile) is solved as one slice times n.
  void reaction(const Eigen::VectorXd& x, double out[4], Eigen::MatrixXd* jacobian = nullptr) {
    out[0] = out[1] = out[2] = out[3] = 0.0;
    // The condensed Jacobian is -sum_j [c_j a a^T + d_j (a b^T + b a^T) + e_j b b^T] with c = S0 - S0^2/h',
    // d = S1 - S0 S1/h', e = S2 - S1^2/h' (below): nine sums over the rollers of c, d, e times cp^2, cp sp, sp^2.
    double c_cc = 0.0, c_cs = 0.0, c_ss = 0.0, d_cc = 0.0, d_cs = 0.0, d_ss = 0.0, e_cc = 0.0, e_cs = 0.0, e_ss = 0.0;
    const int Z = static_cast<int>(psi_.size());
    double du[4] = {0.0, 0.0, 0.0, 0.0};
    if (have_prediction_)
      for (int i = 0; i < 4; ++i) du[i] = x[i] - last_x_[i];
    for (int j = 0; j < Z; ++j) {
      const double cp = cos_psi_[j], sp = sin_psi_[j];
      // Radial displacement of the inner raceway towards roller j at slice k: A + B X_k. Where |B X_k| is below a
      // quarter of A's last digit, every slice's sum rounds to A: the roller is uniform without the loop.
      const double A = x[0] * cp + x[1] * sp + inner_expansion_, B = x[3] * cp - x[2] * sp;
      // (A's last digit is at least |A| 2^-53.)
      if (std::abs(B) * max_abs_x_ < 0.125 * std::numeric_limits<double>::epsilon() * std::abs(A)) {
        di_[0] = A;
        uniform_ = flat_profile_;
        if (!uniform_) std::fill(di_.begin(), di_.end(), A);
      } else {
        bool same = true;
        for (int k = 0; k < n_; ++k) {
          di_[k] = A + B * slice_x_[k];
          same = same && di_[k] == di_[0];
        }
        uniform_ = flat_profile_ && same;
      }
      double* qi = &qi_[static_cast<std::size_t>(j) * n_];
      double* qo = &qo_[static_cast<std::size_t>(j) * n_];
      double slope = 0.0;
      const auto& dv = dv_du_[j];
      const double start =
          have_prediction_ ? v_[j] + dv[0] * du[0] + dv[1] * du[1] + dv[2] * du[2] + dv[3] * du[3] : first_position();
      v_[j] = solve_roller(start, qi, qo, &slope);
      dv_du_[j] = {0.0, 0.0, 0.0, 0.0};
      roller_uniform_[j] = uniform_;
      // The slices' inner loads and stiffnesses enter through their moments: F0 = sum q_k, F1 = sum q_k X_k and
      // S0 = sum q'_k, S1 = sum q'_k X_k, S2 = sum q'_k X_k^2 (g_k = a + X_k b, a = (cp, sp, 0, 0), b = (0, 0, -sp,
      // cp)).
      double F0 = 0.0, F1 = 0.0, S0 = 0.0, S1 = 0.0, S2 = 0.0;
      if (uniform_) {
        roller_inner_[j] = uniform_inner_;
        roller_outer_[j] = uniform_outer_;
        F0 = n_ * uniform_inner_.load;
        F1 = uniform_inner_.load * sum_x_;
        S0 = n_ * uniform_inner_.slope;
        S1 = uniform_inner_.slope * sum_x_;
        S2 = uniform_inner_.slope * sum_x2_;
      } else {
        for (int k = 0; k < n_; ++k) {
          const double X = slice_x_[k];
          F0 += qi[k];
          F1 += qi[k] * X;
          S0 += dqi_[k];
          S1 += dqi_[k] * X;
          S2 += dqi_[k] * X * X;
        }
      }
      out[0] -= F0 * cp;
      out[1] -= F0 * sp;
      out[2] += F1 * sp;
      out[3] -= F1 * cp;
      if (jacobian == nullptr || !(slope > 0.0) || S0 == 0.0) continue;
      const double c = S0 - S0 * S0 / slope, d = S1 - S0 * S1 / slope, e = S2 - S1 * S1 / slope;
      const double cc = cp * cp, cs = cp * sp, ss = sp * sp;
      c_cc += c * cc;
      c_cs += c * cs;
      c_ss += c * ss;
      d_cc += d * cc;
      d_cs += d * cs;
      d_ss += d * ss;
      e_cc += e * cc;
      e_cs += e * cs;
      e_ss += e * ss;
      // dv/du = (S0 a + S1 b) / h'
      dv_du_[j] = {S0 * cp / slope, S0 * sp / slope, -S1 * sp / slope, S1 * cp / slope};
    }
    if (jacobian != nullptr) {
      // a = (cp, sp, 0, 0), b = (0, 0, -sp, cp): a a^T fills the displacement block, b b^T the tilt block and
      // a b^T + b a^T the coupling between them.
      Eigen::MatrixXd& J = *jacobian;
      J.resize(4, 4);
      J(0, 0) = -c_cc;
      J(0, 1) = J(1, 0) = -c_cs;
      J(1, 1) = -c_ss;
      J(2, 2) = -e_ss;
      J(2, 3) = J(3, 2) = e_cs;
      J(3, 3) = -e_cc;
      J(0, 2) = J(2, 0) = d_cs;
      J(0, 3) = J(3, 0) = -d_cc;
      J(1, 2) = J(2, 1) = d_ss;
      J(1, 3) = J(3, 1) = -d_cs;
    }
    have_prediction_ = jacobian != nullptr;
    for (int i = 0; i < 4; ++i) last_x_[i] = x[i];
  }

  /// Writes the slice loads of the rollers the last reaction solved as one slice (their loads are kept per roller
  /// during the iterations and written out once, for the results).
  void store_uniform_slice_loads() {
    for (std::size_t j = 0; j < roller_uniform_.size(); ++j) {
      if (!roller_uniform_[j]) continue;
      std::fill_n(&qi_[j * n_], n_, roller_inner_[j].load);
      std::fill_n(&qo_[j * n_], n_, roller_outer_[j].load);
    }
  }

  /// A slice's load q = K d^(10/9) and its slope dq/dd = (10/9) K d^(1/9), from one power and no division.
  struct SliceLoad {
    double load = 0.0, slope = 0.0;
  };
  [[nodiscard]] SliceLoad slice_load(double d) const {
    if (!(d > 0.0)) return {};
    const double K_root = slice_stiffness_ * std::pow(d, palmgren_exponent - 1.0);
    return {K_root * d, palmgren_exponent * K_root};
  }

  /// The middle of the positions where no slice touches either raceway, or NaN where there are none. A roller
  /// without centrifugal force that fits its gap is free and carries nothing wherever it sits: it is put there
  /// exactly, not by Newton, which would approach the gap's edge from the loaded side and stop at a one-sided load
  /// below the tolerance (seen: 10^-12 N on the inner raceway and none on the outer, "loaded" rollers outside the
  /// load zone).
  [[nodiscard]] double free_position() const {
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    const int slices = uniform_ ? 1 : n_;
    for (int k = 0; k < slices; ++k) {
      lo = std::max(lo, di_[k] - gap_ - crown_[k]);           // the inner contact is open for v >= lo
      hi = std::min(hi, gap_ + crown_[k] + outer_expansion_); // the outer one for v <= hi
    }
    return lo <= hi ? 0.5 * (lo + hi) : std::numeric_limits<double>::quiet_NaN();
  }

  /// A lower bound of the roller's position from its mean approaches: where both contacts close equally, or where
  /// the outer one alone carries the centrifugal force (the answer satisfies both: Fc only pushes outward).
  [[nodiscard]] double first_position() const {
    double a = 0.0, crown = 0.0;
    for (int k = 0; k < n_; ++k) {
      a += di_[k] - crown_[k];
      crown += crown_[k];
    }
    a = a / n_ - gap_;                                     // inner approach at v = 0
    const double b = gap_ + crown / n_ + outer_expansion_; // outer approach is v - b
    double v = 0.5 * (a + b);
    if (centrifugal_ > 0.0)
      v = std::max(v, b + std::pow(centrifugal_ / (n_ * slice_stiffness_), 1.0 / palmgren_exponent));
    return v;
  }

  /// What an evaluation of a roller's equilibrium gives beside its residual: the slope dh/dv, the sum of its
  /// slices' curvatures |q''| = q' (10/9 - 1) / d (the error of a step along the derivatives is at most
  /// curvature dv^2 / 2), and the approach nearest to zero (such a step must not load or unload a slice).
  struct RollerState {
    double slope = 0.0, curvature = 0.0, nearest_zero = std::numeric_limits<double>::infinity();
  };

  /// A contact's part of the curvature and the nearest approach (see RollerState).
  static void add_contact(RollerState& st, double d, const SliceLoad& q, double count) {
    st.nearest_zero = std::min(st.nearest_zero, std::abs(d));
    if (q.slope > 0.0) st.curvature += count * q.slope * (palmgren_exponent - 1.0) / d;
  }

  /// Radial equilibrium of one roller at outward position v: sum(outer) - sum(inner) - Fc = 0.
  double roller_residual(double v, double* qi, double* qo, RollerState& st) const {
    st = RollerState{};
    if (uniform_) {
      const double di = di_[0] - v - gap_ - crown_[0], dout = v - gap_ - crown_[0] - outer_expansion_;
      uniform_inner_ = slice_load(di);
      uniform_outer_ = slice_load(dout);
      add_contact(st, di, uniform_inner_, n_);
      add_contact(st, dout, uniform_outer_, n_);
      st.slope = n_ * (uniform_inner_.slope + uniform_outer_.slope);
      return n_ * (uniform_outer_.load - uniform_inner_.load) - centrifugal_;
    }
    double h = -centrifugal_, dh = 0.0;
    // Neighbouring slices often have the same approach (no tilt, no crowning): reuse the last power evaluation.
    double last_di = std::numeric_limits<double>::quiet_NaN(), last_do = std::numeric_limits<double>::quiet_NaN();
    SliceLoad inner, outer;
    for (int k = 0; k < n_; ++k) {
      const double di = di_[k] - v - gap_ - crown_[k];
      const double dout = v - gap_ - crown_[k] - outer_expansion_;
      if (di != last_di) {
        last_di = di;
        inner = slice_load(di);
      }
      if (dout != last_do) {
        last_do = dout;
        outer = slice_load(dout);
      }
      add_contact(st, di, inner, 1.0);
      add_contact(st, dout, outer, 1.0);
      qi[k] = inner.load;
      qo[k] = outer.load;
      h += outer.load - inner.load;
      dqi_[k] = inner.slope;
      dqo_[k] = outer.slope;
      dh += inner.slope + outer.slope;
    }
    st.slope = dh;
    return h;
  }

  /// Moves the last evaluation's loads by dv along their slopes (the inner approach closes as v grows).
  void advance(double dv, double* qi, double* qo) const {
    if (uniform_) {
      uniform_inner_.load -= uniform_inner_.slope * dv;
      uniform_outer_.load += uniform_outer_.slope * dv;
      return;
    }
    for (int k = 0; k < n_; ++k) {
      qi[k] -= dqi_[k] * dv;
      qo[k] += dqo_[k] * dv;
    }
  }

  /// Newton on the roller's radial position from the last solution, safeguarded by a bracket that is widened
  /// outward or inward only when a Newton step leaves it (h is non-decreasing in v). A Newton step whose
  /// second-order error (curvature dv^2 / 2) is below a tenth of the tolerance, and that loads or unloads no slice,
  /// is taken along the derivatives instead of being evaluated: the loads it gives are the evaluation's to within
  /// that bound, and the slope (the Jacobian's) to within dv / d < 1e-3 relative.
  double solve_roller(double v, double* qi, double* qo, double* slope) const {
    if (centrifugal_ == 0.0) {
      const double free_at = free_position();
      if (!std::isnan(free_at)) {
        if (uniform_) {
          uniform_inner_ = uniform_outer_ = SliceLoad{};
        } else {
          std::fill_n(qi, n_, 0.0);
          std::fill_n(qo, n_, 0.0);
          std::fill(dqi_.begin(), dqi_.end(), 0.0);
          std::fill(dqo_.begin(), dqo_.end(), 0.0);
        }
        *slope = 0.0;
        return free_at;
      }
    }
    const double tol = 1e-13 * force_scale_;
    double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
    double step = std::max(1e-8, 1e-5 * g_.element_diameter_m);
    RollerState st;
    double h = roller_residual(v, qi, qo, st);
    for (int it = 0; it < 200 && std::abs(h) > tol; ++it) {
      if (h < 0.0)
        lo = v;
      else
        hi = v;
      double next = st.slope > 0.0 ? v - h / st.slope : std::numeric_limits<double>::quiet_NaN();
      if (next > lo && next < hi) {
        const double dv = next - v;
        if (std::abs(dv) <= 1e-3 * st.nearest_zero && 0.5 * st.curvature * dv * dv <= 0.1 * tol) {
          advance(dv, qi, qo);
          v = next;
          break;
        }
      } else if (std::isfinite(lo) && std::isfinite(hi)) {
        next = 0.5 * (lo + hi);
      } else {
        next = h < 0.0 ? v + step : v - step;
        step *= 2.0;
      }
      if (next == v) break;
      v = next;
      h = roller_residual(v, qi, qo, st);
    }
    *slope = st.slope;
    return v;
  }

  const BearingGeometry& g_;
  int n_ = 1;
  double slice_length_ = 0.0, slice_stiffness_ = 0.0;
  std::vector<double> slice_x_, crown_, psi_, cos_psi_, sin_psi_, v_, qi_, qo_;
  mutable std::vector<double> di_, dqi_, dqo_;
  std::vector<std::array<double, 4>> dv_du_; ///< each roller's dv/du at last_x_ (zero where it carries no inner load)
  double last_x_[4] = {0.0, 0.0, 0.0, 0.0};
  bool have_prediction_ = false;
  bool flat_profile_ = false;         ///< every slice has the same crown drop
  bool uniform_ = false;              ///< this roller: every slice has the same approach
  double sum_x_ = 0.0, sum_x2_ = 0.0; ///< sums of the slices' positions and their squares
  double max_abs_x_ = 0.0;            ///< the outermost slice's distance from the roller's middle
  mutable SliceLoad uniform_inner_, uniform_outer_;
  std::vector<char> roller_uniform_;                   ///< the last reaction solved roller j as one slice
  std::vector<SliceLoad> roller_inner_, roller_outer_; ///< and these were its slices' loads
  RollerKinematics kin_{};
  double centrifugal_ = 0.0, inner_expansion_ = 0.0, outer_expansion_ = 0.0, gap_ = 0.0;
  double force_scale_ = 1.0;
};

std::string state_text(const Eigen::VectorXd& x) {
  std::ostringstream os;
  os.precision(6);
  os << "(dy, dz) = (" << x[0] * 1e6 << ", " << x[1] * 1e6 << ") um, (ty, tz) = (" << x[2] * 1e3 << ", " << x[3] * 1e3
     << ") mrad";
  return os.str();
}

} // namespace

QuasiStaticResult solve_roller_bearing(const BearingGeometry& g, const Lubricant& lub, const OperatingPoint& op,
                                       const QuasiStaticOptions& o) {
  if (op.axial_load_N != 0.0)
    throw InputError("operating.axial_load", "a " + to_string(g.type) + " bearing carries no axial load");
  if (op.held[0])
    throw InputError("operating.axial_displacement",
                     "a " + to_string(g.type) + " bearing has no axial stiffness: its axial position cannot be held");
  double applied5[5];
  applied_load_vector(op, applied5);
  const double applied[4] = {applied5[1], applied5[2], applied5[3], applied5[4]};
  RollerBearingModel model(g, op, o);
  const double L = g.element_length_m;
  const double Fr = std::hypot(applied[0], applied[1]);
  const double M = std::hypot(applied[2], applied[3]);
  const double scale = std::max({Fr, M / L, 1.0});
  model.set_force_scale(scale);

  Eigen::VectorXd x = Eigen::VectorXd::Zero(4);
  const double whole_roller = model.slice_stiffness() * g.slices;
  if (Fr > 0.0) {
    const double Q = 4.08 * Fr / g.element_count;
    const double dr =
        std::max(0.0, 0.5 * g.radial_clearance_m) + 2.0 * std::pow(Q / whole_roller, 1.0 / palmgren_exponent);
    x[0] = applied[0] / Fr * dr;
    x[1] = applied[1] / Fr * dr;
  }
  if (M > 0.0) {
    // The rollers at the ends of the tilt plane carry the moment as a couple over half their length.
    const double Q = 8.0 * M / (g.element_count * L);
    const double reach =
        std::max(0.0, 0.5 * g.radial_clearance_m) + 2.0 * std::pow(Q / whole_roller, 1.0 / palmgren_exponent);
    x[2] = applied[2] / M * reach / (0.25 * L);
    x[3] = applied[3] / M * reach / (0.25 * L);
  }
  for (int k = 0; k < 4; ++k)
    if (op.held[k + 1]) x[k] = op.held_value[k + 1];
  RingProblem p;
  p.max_iterations = o.max_iterations;
  p.free = {!op.held[1], !op.held[2], !op.held[3], !op.held[4]};
  p.tolerance = Eigen::VectorXd::Constant(4, o.relative_tolerance * scale);
  p.tolerance[2] = p.tolerance[3] = o.relative_tolerance * scale * L;
  p.max_step = Eigen::VectorXd::Constant(4, 0.01 * g.element_diameter_m);
  p.max_step[2] = p.max_step[3] = 0.01 * g.element_diameter_m / L;
  const double k0 = scale / (1e-3 * g.element_diameter_m);
  p.spring = Eigen::VectorXd::Constant(4, k0);
  p.spring[2] = p.spring[3] = k0 * L * L;
  // The Jacobian is formed with every residual; Newton asks for it at the last accepted point, so it is reused.
  // So is the reaction: the solution is the last point evaluated, whose reaction, Jacobian and slice loads (the
  // model's) the results below take without evaluating it again.
  Eigen::VectorXd last_x = Eigen::VectorXd::Constant(4, std::numeric_limits<double>::quiet_NaN());
  Eigen::MatrixXd last_J(4, 4);
  double last_reaction[4] = {0.0, 0.0, 0.0, 0.0};
  long evaluations = 0; // ring reactions evaluated: the load continuation's work bound
  const auto evaluate_at = [&](const Eigen::VectorXd& xv) {
    if (xv == last_x) return;
    ++evaluations;
    model.reaction(xv, last_reaction, &last_J);
    last_x = xv;
  };
  p.residual = [&](const Eigen::VectorXd& xv, Eigen::VectorXd& r) {
    evaluate_at(xv);
    for (int k = 0; k < 4; ++k) r[k] = applied[k] + last_reaction[k];
    return true;
  };
  p.jacobian = [&](const Eigen::VectorXd& xv, Eigen::MatrixXd& J) {
    evaluate_at(xv);
    J = last_J;
    return true;
  };
  p.reset_elements = [&] { model.reset_rollers(); };
  const Eigen::VectorXd start = x;
  RingSolution sol = solve_ring_direct(p, x);
  const char* path = "direct";
  if (!sol.converged) {
    const RingSolution first = sol;
    sol = solve_ring_homotopy(p, start);
    path = "homotopy";
    const RingSolution homotopy = sol;
    if (!sol.converged) {
      // Tiny loads beside the rollers' centrifugal force: a load continuation from at least that force
      // (ring_equilibrium.hpp), as for ball bearings.
      const Eigen::Map<const Eigen::Vector4d> loads(applied);
      const double floor = std::max(1e-3 * scale, model.centrifugal());
      const Eigen::VectorXd increment = well_posed_load_increment(p, loads, {{0, 2, 1.0}, {2, 2, L}}, floor);
      // Bounded by ring reactions (~30 us each for P3's NU 232): 50 000 of them, about a second and a half.
      sol = solve_ring_load_continuation(p, loads, increment, start, [&] { return evaluations > 50'000; });
      path = "load continuation";
    }
    if (!sol.converged) {
      std::ostringstream os;
      os << "roller bearing equilibrium did not converge after " << first.iterations
         << " Newton iterations: last residual " << first.report.residual.transpose() << " (N, N m); started from "
         << state_text(start) << ", stopped at " << state_text(first.x) << "; the spring homotopy stopped at "
         << state_text(homotopy.x) << "; the load continuation from doubled loads failed too";
      throw SolverError(os.str());
    }
  }
  x = sol.x;
  evaluate_at(x);
  model.store_uniform_slice_loads();
  const double* reaction = last_reaction;

  QuasiStaticResult res;
  res.converged = true;
  res.iterations = sol.iterations;
  res.solution_path = path;
  res.held = op.held;
  double worst = 0.0;
  for (int k = 0; k < 4; ++k) {
    res.applied[k + 1] = applied[k];
    res.reaction[k + 1] = reaction[k];
    if (op.held[k + 1]) {
      res.constraint_reaction[k + 1] = -(applied[k] + reaction[k]);
      continue;
    }
    worst = std::max(worst, std::abs(applied[k] + reaction[k]) / (k < 2 ? scale : scale * L));
  }
  res.residual_relative = worst;
  // Stiffness K = -d(reaction)/du from the condensed Jacobian (exact: the rollers' radial DOFs condensed); no axial.
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) res.stiffness[i + 1][j + 1] = -last_J(i, j);
  res.radial_displacement_y_m = x[0];
  res.radial_displacement_z_m = x[1];
  res.radial_displacement_m = std::hypot(x[0], x[1]);
  res.tilt_y_rad = x[2];
  res.tilt_z_rad = x[3];
  res.tilt_rad = std::hypot(x[2], x[3]);
  res.cage_speed_rad_s = model.kinematics().cage_speed_rad_s;
  res.inner_ring_expansion_m = model.inner_expansion();
  res.outer_ring_expansion_m = model.outer_expansion();
  // Load zone (Harris): rollers are loaded where dr cos(psi) exceeds the radial clearance Pd/2.
  const double half_clearance = 0.5 * g.radial_clearance_m - model.inner_expansion() + model.outer_expansion();
  if (res.radial_displacement_m > 0.0) {
    const double c = half_clearance / res.radial_displacement_m;
    res.load_zone_half_angle_rad = c >= 1.0 ? 0.0 : (c <= -1.0 ? constants::pi : std::acos(c));
  }

  const double D = g.element_diameter_m;
  const double gamma = D / g.pitch_diameter_m;
  const double Ep = reduced_modulus(g.ring_material, g.element_material);
  const LubricationState ls = lubrication_state(lub, op.lubricant_temperature_K);
  const double u = model.kinematics().entrainment_m_s;
  res.elements.reserve(g.element_count);
  for (int j = 0; j < g.element_count; ++j) {
    ElementReport e;
    e.azimuth_rad = model.azimuth(j);
    e.centrifugal_force_N = model.centrifugal();
    e.orbital_speed_rad_s = model.kinematics().cage_speed_rad_s;
    e.spin_speed_rad_s = model.kinematics().roller_speed_rad_s;
    const double* qi = model.inner_loads(j);
    const double* qo = model.outer_loads(j);
    e.inner_slice_loads_N.assign(qi, qi + g.slices);
    e.outer_slice_loads_N.assign(qo, qo + g.slices);
    e.inner = report_line_contact(qi, g.slices, model.slice_length(), 0.5 * D * (1.0 - gamma), Ep, u,
                                  g.element_roughness_m, g.inner_raceway_roughness_m, ls, o);
    e.outer = report_line_contact(qo, g.slices, model.slice_length(), 0.5 * D * (1.0 + gamma), Ep, u,
                                  g.element_roughness_m, g.outer_raceway_roughness_m, ls, o);
    res.max_inner_load_N = std::max(res.max_inner_load_N, e.inner.load_N);
    res.max_outer_load_N = std::max(res.max_outer_load_N, e.outer.load_N);
    res.max_inner_pressure_Pa = std::max(res.max_inner_pressure_Pa, e.inner.max_pressure_Pa);
    res.max_outer_pressure_Pa = std::max(res.max_outer_pressure_Pa, e.outer.max_pressure_Pa);
    res.elements.push_back(std::move(e));
  }
  return res;
}

} // namespace rbsim
