// Verification of the time-domain dynamics foundation (docs/theory/dynamics.md): the CVODE wrapper on a stiff
// problem with a known solution, and the planar needle-bearing model's invariants.
#include <gtest/gtest.h>

#include <cmath>

#include "../test_support.hpp"
#include "rbsim/app/dynamics_run.hpp"
#include "rbsim/app/dynamics_window.hpp"
#include "rbsim/contact/hertz_line.hpp"
#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"
#include "rbsim/dynamics/needle_dynamics.hpp"
#include "rbsim/dynamics/stiff_integrator.hpp"
#include "rbsim/losses/loss_context.hpp"
#include "rbsim/losses/losses.hpp"
#include "rbsim/materials/material.hpp"

using namespace rbsim;

TEST(StiffIntegrator, FollowsAStiffProblemToItsTolerance) {
  // y' = -k (y - cos t) - sin t has the solution y = cos t for y(0) = 1, at any stiffness k.
  for (bool band : {false, true}) {
    StiffIntegratorOptions o;
    o.relative_tolerance = 1e-8;
    o.absolute_tolerance = {1e-10};
    if (band) o.band = std::make_pair(0, 0);
    const double k = 1e6;
    StiffIntegrator integ(
        1,
        [&](double t, const double* y, double* yd) {
          yd[0] = -k * (y[0] - std::cos(t)) - std::sin(t);
          return true;
        },
        o);
    const double y0 = 1.0;
    integ.reset(0.0, &y0);
    double y = 0.0;
    for (double t : {0.5, 1.0, 2.0}) {
      integ.advance_to(t, &y);
      EXPECT_NEAR(y, std::cos(t), 1e-6) << t;
    }
    EXPECT_LT(integ.stats().steps, 2000) << "a stiff solver takes large steps on the slow solution";
  }
}

// The same problem through a user Jacobian factored sparse (KLU) and dense.
TEST(StiffIntegrator, SparseAndDenseNewtonMatricesAgree) {
  // Two decoupled stiff modes with the solution y = (cos t, sin t).
  const double k = 1e6;
  const auto rhs = [&](double t, const double* y, double* yd) {
    yd[0] = -k * (y[0] - std::cos(t)) - std::sin(t);
    yd[1] = -k * (y[1] - std::sin(t)) + std::cos(t);
    return true;
  };
  const auto jac = [&](double, const double*, const double*, double* J, double*, double*) {
    J[0] = -k, J[1] = 0.0, J[2] = 0.0, J[3] = -k;
    return true;
  };
  for (bool sparse : {false, true}) {
    StiffIntegratorOptions o;
    o.relative_tolerance = 1e-8;
    o.absolute_tolerance = {1e-10, 1e-10};
    if (sparse) o.sparsity = SparsityPattern{{0, 1, 2}, {0, 1}};
    StiffIntegrator integ(2, rhs, o, nullptr, jac);
    const double y0[2] = {1.0, 0.0};
    integ.reset(0.0, y0);
    double y[2] = {0.0, 0.0};
    integ.advance_to(1.0, y);
    EXPECT_NEAR(y[0], std::cos(1.0), 1e-6) << sparse;
    EXPECT_NEAR(y[1], std::sin(1.0), 1e-6) << sparse;
    EXPECT_GT(integ.stats().jacobian_evaluations, 0) << "the user Jacobian is used";
  }
  StiffIntegratorOptions bad;
  bad.absolute_tolerance = {1e-10, 1e-10};
  bad.sparsity = SparsityPattern{{0, 1}, {0}};
  EXPECT_THROW(StiffIntegrator(2, rhs, bad, nullptr, jac), ModelError) << "a pattern of the wrong size is refused";
}

TEST(StiffIntegrator, ReportsFailureWithTheState) {
  StiffIntegratorOptions o;
  o.absolute_tolerance = {1e-10};
  StiffIntegrator integ(
      1, [](double, const double*, double*) { return false; }, o,
      [](const double* y) { return "y = " + std::to_string(y[0]); });
  const double y0 = 1.0;
  integ.reset(0.0, &y0);
  double y = 0.0;
  try {
    integ.advance_to(1.0, &y);
    FAIL() << "no failure";
  } catch (const SolverError& e) { EXPECT_NE(std::string(e.what()).find("y = 1"), std::string::npos) << e.what(); }
}

namespace {

Case p0_case() {
  Case c = test::example_case("p0_needle_bearing");
  c.operating.radial_load_N = 3000.0;
  return c;
}
} // namespace

// Without traction, damping, friction, drive and load the model is conservative: the energy drift shrinks with the
// integrator tolerance.
TEST(NeedleDynamics, ConservesEnergyWithoutDissipation) {
  const Case c = p0_case();
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  NeedleDynamicsOptions o;
  o.traction = false;
  o.contact_damping_ratio = 0.0;
  o.needle_contact.max_damping = 0.0;
  o.needle_contact.friction = 0.0;
  o.outer_ring_free = true;
  o.misalignment_x_rad = 1e-3; // a held ring slope does no work: tilted contacts, needle tilt and skew in play
  NeedleDynamicsModel m(c.bearing, c.lubricant, c.operating, c.losses.traction, o);
  std::vector<double> y0 = m.initial_state(q); // loaded positions released: the set vibrates and orbits
  for (int j = 0; j < m.layout().needles; ++j) {
    double* s = &y0[m.layout().needle(j)];
    s[7] += 0.05 * std::sin(j), s[8] += 0.05 * std::cos(j); // tilt rates, rad/s
  }
  const double E0 = m.energy(y0.data());
  double previous = 1.0;
  for (double rtol : {1e-6, 1e-7}) {
    StiffIntegratorOptions io;
    io.relative_tolerance = rtol;
    io.absolute_tolerance = m.absolute_tolerances();
    for (double& a : io.absolute_tolerance) a *= rtol / 1e-3;
    StiffIntegrator integ(
        m.layout().size(), [&](double t, const double* y, double* yd) { return m.rhs(t, y, yd); }, io);
    integ.reset(0.0, y0.data());
    std::vector<double> y(y0.size());
    integ.advance_to(1e-4, y.data());
    const double drift = std::abs(m.energy(y.data()) / E0 - 1.0);
    EXPECT_LT(drift, previous) << rtol;
    previous = drift;
  }
  EXPECT_LT(previous, 1e-5);
}

// Started from the quasi-static equilibrium with damped contacts, the loaded set stays at it: the contact forces and
// the ring displacement match the quasi-static model and the set orbits at the epicyclic speed.
TEST(NeedleDynamics, StaysAtTheQuasiStaticEquilibrium) {
  const Case c = p0_case();
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  NeedleDynamicsOptions o;
  o.traction = false;
  o.contact_damping_ratio = 0.3;
  o.needle_contact.max_damping = 200.0;
  NeedleDynamicsModel m(c.bearing, c.lubricant, c.operating, c.losses.traction, o);
  std::vector<double> y = m.initial_state(q);
  StiffIntegratorOptions io;
  io.relative_tolerance = 1e-5;
  io.absolute_tolerance = m.absolute_tolerances();
  StiffIntegrator integ(
      m.layout().size(), [&](double t, const double* s, double* d) { return m.rhs(t, s, d); }, io,
      [&](const double* s) { return m.describe(s); });
  integ.reset(0.0, y.data());
  integ.advance_to(5e-4, y.data());
  NeedleDynamicsSnapshot s;
  m.snapshot(y.data(), s);
  double Qmax = 0.0, orbit = 0.0;
  for (int j = 0; j < m.layout().needles; ++j) {
    Qmax = std::max(Qmax, s.inner_load_N[j]);
    orbit += s.orbit_speed_rad_s[j] / m.layout().needles;
  }
  EXPECT_NEAR(Qmax / q.max_inner_load_N, 1.0, 0.03);
  EXPECT_NEAR(-y[0] / q.radial_displacement_y_m, 1.0, 0.03);
  EXPECT_NEAR(orbit / q.cage_speed_rad_s, 1.0, 0.02);
}

namespace {
/// P0 with traction (the case's Eyring law in series with the fluid's elastic limit, G = 1 GPa) and more damping than
/// the example (raceway contacts zeta = 0.3, needle contacts 200 N s/m), from the quasi-static equilibrium, CVODE's
/// own difference Jacobian, rtol 1e-3: the run of the traction and energy-ledger tests. Built in place (the
/// integrator refers to the model).
struct DampedTractionRun {
  static NeedleDynamicsOptions options() {
    NeedleDynamicsOptions o;
    o.fluid_shear_modulus_Pa = 1e9;
    o.contact_damping_ratio = 0.3;
    o.needle_contact.max_damping = 200.0;
    return o;
  }
  StiffIntegratorOptions integrator_options() const {
    StiffIntegratorOptions io;
    io.absolute_tolerance = m.absolute_tolerances();
    return io;
  }
  Case c = p0_case();
  QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  NeedleDynamicsModel m{c.bearing, c.lubricant, c.operating, c.losses.traction, options()};
  std::vector<double> y = m.initial_state(q);
  StiffIntegrator integ{m.layout().size(), [this](double t, const double* s, double* d) { return m.rhs(t, s, d); },
                        integrator_options(), [this](const double* s) { return m.describe(s); }};
  DampedTractionRun() { integ.reset(0.0, y.data()); }
  DampedTractionRun(const DampedTractionRun&) = delete;
  DampedTractionRun& operator=(const DampedTractionRun&) = delete;
};
} // namespace

// With traction (the case's Eyring law in series with the fluid's elastic limit, G = 1 GPa), the driven set rolls:
// it orbits at the epicyclic speed and carries the quasi-static loads.
TEST(NeedleDynamics, RollsWithTractionAtTheEpicyclicSpeed) {
  DampedTractionRun run;
  const QuasiStaticResult& q = run.q;
  NeedleDynamicsModel& m = run.m;
  std::vector<double>& y = run.y;
  StiffIntegrator& integ = run.integ;
  // The energy ledger of the model at states along the run (an identity of the right-hand side, for any state):
  // what the drive and the load put in, less what the needles' and the ring's mechanical energy takes up, is
  // dissipated -- at least the raceway and needle-needle friction (damping adds to it). This replaced the sign of the
  // drive torque at t = 0.5 ms, which is not a property of the model: in this run's first half millisecond the
  // sampled drive torque swings by up to +-0.1 N m between outputs 10 us apart (also with the integrator landing on
  // each output time), and the old assertion held or failed with round-off (issue 18 note, docs/theory/dynamics.md).
  const NeedleDynamicsParameters par = m.parameters();
  for (int probe = 0; probe <= 10; ++probe) {
    SCOPED_TRACE(probe);
    if (probe > 0) integ.advance_to(5e-5 * probe, y.data()); // to t = 0.5 ms
    std::vector<double> rate(y.size()), ahead(y.size());
    ASSERT_TRUE(m.rhs(0.0, y.data(), rate.data()));
    const double dt = 1e-10;
    for (std::size_t i = 0; i < y.size(); ++i) ahead[i] = y[i] + dt * rate[i];
    const double energy_rate = (m.energy(ahead.data()) - m.energy(y.data())) / dt;
    NeedleDynamicsSnapshot p;
    m.snapshot(y.data(), p);
    const double drive = p.drive_torque_Nm * par.ring_speed_rad_s, load = par.load_x_N * y[2] + par.load_y_N * y[3];
    const double friction = p.raceway_sliding_power_W + p.needle_needle_power_W;
    const double resolution = 1e-4 * (std::abs(drive) + std::abs(load) + std::abs(energy_rate)) + 1e-6;
    EXPECT_GE(drive + load - energy_rate, friction - resolution)
        << "drive " << drive << " W, load " << load << " W, dE/dt " << energy_rate << " W, friction " << friction;
    EXPECT_GT(friction, 0.0);
  }
  NeedleDynamicsSnapshot s;
  m.snapshot(y.data(), s);
  double Qmax = 0.0, orbit = 0.0, hmin = 1.0;
  for (int j = 0; j < m.layout().needles; ++j) {
    Qmax = std::max(Qmax, s.inner_load_N[j]);
    orbit += s.orbit_speed_rad_s[j] / m.layout().needles;
    if (s.inner_film_m[j] > 0.0) hmin = std::min(hmin, s.inner_film_m[j]);
  }
  EXPECT_NEAR(orbit / q.cage_speed_rad_s, 1.0, 0.005);
  EXPECT_NEAR(Qmax / q.max_inner_load_N, 1.0, 0.03);
  EXPECT_GT(hmin, 0.1e-6);
  EXPECT_LT(hmin, 1e-6);
}

// The energy ledger integrated along a run: drive work + load work - change of mechanical energy equals the work
// of the friction (raceway traction, needle-needle) and of the contacts' normal damping, each integrated with the
// state (extra states whose rates are the snapshot's powers, under the integrator's error control), not summed over
// samples: the drive torque swings by ~0.1 N m within microseconds, and trapezoids over 2000 step-state samples
// moved the drive work between 2.8 and 33 uJ as the sample count changed. On interpolated states even the sampled
// friction was 10^3-10^4 too high (docs/theory/dynamics.md, "What the window resolves"). Before the damping was
// integrated too, the test bounded drive + load - dE by 3 % of the load's work: a round-off-level change of the
// quasi-static start (2026-12-17) moved that from 1.6 to 14 uJ, all of it damping of a different impact.
TEST(NeedleDynamics, IntegratedEnergyLedgerCloses) {
  DampedTractionRun run;
  NeedleDynamicsModel& m = run.m;
  const NeedleDynamicsParameters par = m.parameters();
  const int n = m.layout().size();
  std::vector<double> y = run.y;
  y.resize(n + 3, 0.0); // + drive work, friction work, damping work
  // Tolerances 10^3 tighter than the run's (rtol 1e-6). Measured 2026-12-17 with the run's own rtol 1e-3: friction
  // 1.08 uJ, damping 1.58 uJ, dissipated 2.04 uJ (the ledger open by 0.6 uJ: the positions' error of 1 nm in ~2 um
  // approaches is worth uJ of the contacts' mJ of elastic energy); at 1e-4, 1e-5, 1e-6, 1e-7: friction 0.046, 0.045,
  // 0.0445, 0.0445 uJ, damping 1.458, 1.457, 1.457, 1.457 uJ, dissipated 1.497, 1.505, 1.5015, 1.5014 uJ -- at 1e-6
  // the ledger closes to 0.1 nJ. The friction work at rtol 1e-3 is 24x the converged value (examples use 1e-5).
  StiffIntegratorOptions io = run.integrator_options();
  io.relative_tolerance *= 1e-3;
  for (double& a : io.absolute_tolerance) a *= 1e-3;
  io.absolute_tolerance.resize(n + 3, 1e-12); // 1 pJ
  NeedleDynamicsSnapshot s;
  StiffIntegrator integ{n + 3,
                        [&](double t, const double* state, double* rate) {
                          if (!m.rhs(t, state, rate)) return false;
                          m.snapshot(state, s);
                          rate[n] = s.drive_torque_Nm * par.ring_speed_rad_s;
                          rate[n + 1] = s.raceway_sliding_power_W + s.needle_needle_power_W;
                          rate[n + 2] = s.contact_damping_power_W;
                          return true;
                        },
                        io};
  integ.reset(0.0, y.data());
  const double E0 = m.energy(y.data()), x0 = y[0], y0 = y[1];
  integ.advance_to(5e-4, y.data());
  const double drive_work = y[n], friction_work = y[n + 1], damping_work = y[n + 2];
  const double load_work = par.load_x_N * (y[0] - x0) + par.load_y_N * (y[1] - y0);
  const double energy_change = m.energy(y.data()) - E0;
  const double dissipated = drive_work + load_work - energy_change;
  const double exchanged = std::abs(drive_work) + std::abs(load_work) + std::abs(energy_change);
  const std::string ledger = "drive " + std::to_string(drive_work * 1e6) + " uJ, load " +
                             std::to_string(load_work * 1e6) + " uJ, dE " + std::to_string(energy_change * 1e6) +
                             " uJ, friction " + std::to_string(friction_work * 1e6) + " uJ, damping " +
                             std::to_string(damping_work * 1e6) + " uJ";
  EXPECT_GE(friction_work, 0.0) << ledger;
  EXPECT_GE(damping_work, 0.0) << ledger;
  EXPECT_LT(std::abs(dissipated - friction_work - damping_work), 1e-3 * exchanged) << ledger;
}

// The local finite-difference Jacobian (a needle column re-evaluates only that needle's contacts) equals the
// column-by-column difference quotients of the whole right-hand side (with needle-needle contact active), aligned and
// with a misaligned ring and tilted, skewed needles. The ring's acceleration rows are the exception the reference
// cannot judge: there it differences a sum of Z outer-contact forces of up to ~10^3 N, whose round-off
// (~eps sum|Q|) hides a change of one unloaded needle's force by 10^-16 N over a slope step of 10^-11; the local
// Jacobian differences that needle's own contact and resolves it. Those rows are compared within the reference's
// round-off, every other row to 1e-8 of its column.
TEST(NeedleDynamics, LocalJacobianAgreesWithFiniteDifferences) {
  for (bool misaligned : {false, true}) {
    const Case c = p0_case();
    const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
    NeedleDynamicsOptions o = dynamics_case_defaults();
    if (misaligned) o.misalignment_y_rad = 1e-3;
    NeedleDynamicsModel m(c.bearing, c.lubricant, c.operating, c.losses.traction, o);
    std::vector<double> y = m.initial_state(q);
    if (misaligned)
      for (int j = 0; j < m.layout().needles; ++j) {
        double* s = &y[m.layout().needle(j)];
        s[5] += 2e-4 * std::cos(j), s[6] += 2e-4 * std::sin(j), s[7] += 0.1 * std::sin(j), s[8] -= 0.1;
      }
    {
      // Press needle 1 against needle 0 by 0.5 um and give it some slip.
      double* a = &y[m.layout().needle(0)];
      double* b = &y[m.layout().needle(1)];
      const double dx = b[0] - a[0], dy = b[1] - a[1], d = std::hypot(dx, dy), want = 2e-3 - 0.5e-6;
      b[0] = a[0] + dx / d * want;
      b[1] = a[1] + dy / d * want;
      b[2] += 1e-3;
      b[4] += 50.0;
    }
    const int n = m.layout().size();
    std::vector<double> f(n), J(static_cast<std::size_t>(n) * n), w1(n), w2(n), yp(n), fp(n);
    ASSERT_TRUE(m.rhs(0.0, y.data(), f.data()));
    ASSERT_TRUE(m.jacobian(0.0, y.data(), f.data(), J.data(), w1.data(), w2.data()));
    NeedleDynamicsSnapshot snap;
    m.snapshot(y.data(), snap);
    double outer_load_sum = std::abs(c.operating.radial_load_N);
    for (double Q : snap.outer_load_N) outer_load_sum += Q;
    const double ring_mass = m.parameters().ring_mass_kg;
    const std::vector<double> scale = m.absolute_tolerances();
    double worst = 0.0, worst_ring = 0.0;
    for (int k = 0; k < n; ++k) {
      const double h = 1e-7 * std::max(std::abs(y[k]), 1e3 * scale[k]);
      yp = y;
      yp[k] += h;
      ASSERT_TRUE(m.rhs(0.0, yp.data(), fp.data()));
      double column = 0.0;
      for (int i = 0; i < n; ++i) column = std::max(column, std::abs((fp[i] - f[i]) / h));
      const double ring_round_off = 2.2e-16 * outer_load_sum / (h * ring_mass);
      for (int i = 0; i < n; ++i) {
        const double error = std::abs(J[static_cast<std::size_t>(k) * n + i] - (fp[i] - f[i]) / h);
        if (k >= NeedleDynamicsLayout::ring && (i == 2 || i == 3))
          worst_ring = std::max(worst_ring, error / (ring_round_off + 1e-8 * column));
        else
          worst = std::max(worst, error / column);
      }
    }
    EXPECT_LT(worst, 1e-8) << (misaligned ? "misaligned" : "aligned");
    EXPECT_LT(worst_ring, 1.0) << (misaligned ? "misaligned" : "aligned") << ": ring rows beyond the round-off";
  }
}

// Every non-zero of the Jacobian (column by column differences, needle-needle contact active) lies in the pattern the
// sparse Newton matrix is built on, and the pattern is much smaller than the dense matrix.
TEST(NeedleDynamics, JacobianPatternHoldsEveryNonZero) {
  const Case c = p0_case();
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  NeedleDynamicsModel m(c.bearing, c.lubricant, c.operating, c.losses.traction, dynamics_case_defaults());
  std::vector<double> y = m.initial_state(q);
  for (int j = 0; j < m.layout().needles; ++j) {
    y[m.layout().needle(j) + 4] += 10.0 * j;                 // some slip
    y[m.layout().needle(j) + 5] += 1e-4 * std::cos(0.7 * j); // and tilt
    y[m.layout().needle(j) + 8] += 0.1 * std::sin(0.3 * j);
  }
  const int n = m.layout().size();
  const SparsityPattern p = m.jacobian_pattern();
  ASSERT_EQ(static_cast<int>(p.column_start.size()), n + 1);
  EXPECT_LT(p.row_index.size(), static_cast<std::size_t>(n) * n / 5);
  std::vector<double> f(n), yp(n), fp(n);
  ASSERT_TRUE(m.rhs(0.0, y.data(), f.data()));
  int outside = 0;
  for (int k = 0; k < n; ++k) {
    yp = y;
    yp[k] += 1e-7 * std::max(std::abs(y[k]), 1e-6);
    ASSERT_TRUE(m.rhs(0.0, yp.data(), fp.data()));
    std::vector<bool> in(n, false);
    for (int e = p.column_start[k]; e < p.column_start[k + 1]; ++e) in[p.row_index[e]] = true;
    EXPECT_TRUE(in[k]) << "diagonal of column " << k;
    for (int i = 0; i < n; ++i)
      if (!in[i] && fp[i] != f[i]) ++outside;
  }
  EXPECT_EQ(outside, 0);
}

// The sparse (KLU) and dense Newton matrices integrate the same trajectory to the integrator's tolerance.
TEST(NeedleDynamics, SparseAndDenseLinearSolversAgree) {
  const Case c = p0_case();
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  NeedleDynamicsModel m(c.bearing, c.lubricant, c.operating, c.losses.traction, dynamics_case_defaults());
  std::vector<std::vector<double>> ends;
  for (bool sparse : {false, true}) {
    std::vector<double> y = m.initial_state(q);
    StiffIntegratorOptions io;
    io.relative_tolerance = 1e-7;
    io.absolute_tolerance = m.absolute_tolerances();
    if (sparse) io.sparsity = m.jacobian_pattern();
    StiffIntegrator integ(
        m.layout().size(), [&](double t, const double* s, double* d) { return m.rhs(t, s, d); }, io, nullptr,
        [&](double t, const double* s, const double* f, double* J, double* w1, double* w2) {
          return m.jacobian(t, s, f, J, w1, w2);
        });
    integ.reset(0.0, y.data());
    integ.advance_to(2e-4, y.data());
    ends.push_back(y);
  }
  // Positions agree to far below the contact deflections (~1 um).
  double worst = 0.0;
  for (int j = 0; j < m.layout().needles; ++j)
    for (int st : {0, 1}) {
      const int k = m.layout().needle(j) + st;
      worst = std::max(worst, std::abs(ends[0][k] - ends[1][k]));
    }
  EXPECT_LT(worst, 0.02e-6);
}

// The "dynamics" analysis of the P0 example: its window carries the quasi-static loads, and P0's hysteresis and
// drag models on the dynamic state give the quasi-static values (the needles roll; sliding heats are small).
TEST(NeedleDynamics, AnalysisWindowMatchesTheQuasiStaticLosses) {
  const Case c = test::example_case("p0_needle_dynamics");
  const Results r = run_case(c);
  ASSERT_TRUE(r.dynamics);
  const DynamicsSample& w = r.dynamics->average;
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  const LossReport local = evaluate_losses("p0_needle", LossContext{c.bearing, c.lubricant, c.operating, q, c.losses});
  EXPECT_NEAR(w.max_inner_load_N / q.max_inner_load_N, 1.0, 0.03);
  EXPECT_NEAR(w.hysteresis_W / local.by_source_W.at("elastic_hysteresis"), 1.0, 0.05);
  EXPECT_NEAR(w.oil_drag_W / local.by_source_W.at("oil_drag"), 1.0, 0.05);
  // Rolling at the epicyclic speed: the raceway sliding heat is a small part of the rolling heats (it would not be
  // if the needles skidded; the needle-needle heat is bounded in known_deviations.cpp).
  EXPECT_GT(w.raceway_sliding_power_W, 0.0);
  EXPECT_LT(w.raceway_sliding_power_W, 0.1 * (w.hysteresis_W + w.oil_drag_W));
  EXPECT_NEAR(w.mean_orbit_speed_rad_s / r.dynamics->epicyclic_orbit_speed_rad_s, 1.0, 0.005);
  EXPECT_EQ(static_cast<int>(r.dynamics->samples.size()), 40); // 0.5 revolutions x 80 outputs
}

// The window's mean drive torque is a mean of sampled states that scatter by more than it. The rule that says so
// (warn_if_window_mean_unresolved): a mean within two standard errors of zero is reported, one beyond is not --
// checked on synthetic samples. On the P0 example (80 outputs per revolution, a quarter revolution averaged) the
// mean changes by more than a fifth of itself when the output density doubles while the heat does not; with BDF
// order 5 it also lay within two standard errors of zero and was reported, with order 2 (since 2026-12-17) it
// stands at 2.2 of them (measured) and is not -- the rule's 2-sigma convention is marginal there, so the test bounds
// it: under three standard errors. The P1 example's drive torque stands far out of its scatter and carries no warning.
TEST(NeedleDynamics, UnresolvedDriveTorqueIsSaidSo) {
  const auto unresolved_said = [](const std::vector<std::string>& warnings) {
    return std::any_of(warnings.begin(), warnings.end(), [](const std::string& w) {
      return w.find("mean drive torque") != std::string::npos && w.find("do not quote it") != std::string::npos;
    });
  };
  const auto standard_errors_from_zero = [](const DynamicsRun& run) {
    double sum = 0.0, sum2 = 0.0, n = 0.0;
    for (const DynamicsSample& s : run.samples)
      if (s.time_s >= run.window_start_s - 1e-12)
        sum += s.drive_torque_Nm, sum2 += s.drive_torque_Nm * s.drive_torque_Nm, n += 1.0;
    const double mean = sum / n, spread = std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1.0)));
    return std::abs(mean) / (spread / std::sqrt(n));
  };
  {
    // Synthetic: +-1 alternating around a mean of 0.1 (SE ~ 1/sqrt(40)) is unresolved; around 1.0 it is not.
    for (const double mean : {0.1, 1.0}) {
      DynamicsRun run;
      for (int k = 0; k < 40; ++k) {
        DynamicsSample s;
        s.time_s = k;
        s.drive_torque_Nm = mean + (k % 2 == 0 ? 1.0 : -1.0);
        run.samples.push_back(s);
      }
      warn_if_window_mean_unresolved(
          run, [](const DynamicsSample& s) { return s.drive_torque_Nm; }, "drive torque");
      EXPECT_EQ(unresolved_said(run.warnings), mean < 0.5) << mean;
    }
  }
  Case c = test::example_case("p0_needle_dynamics");
  const DynamicsRun coarse = run_dynamics(c);
  c.dynamics.outputs_per_revolution *= 2;
  const DynamicsRun fine = run_dynamics(c);
  const double a = coarse.average.drive_torque_Nm, b = fine.average.drive_torque_Nm;
  EXPECT_GT(std::abs(a - b), 0.2 * std::max(std::abs(a), std::abs(b))) << a << " vs " << b << " N m";
  EXPECT_NEAR(coarse.average.hysteresis_W / fine.average.hysteresis_W, 1.0, 1e-3);
  const double z = standard_errors_from_zero(coarse);
  EXPECT_LT(z, 3.0) << "the P0 example's mean drive torque " << a << " N m";
  EXPECT_EQ(unresolved_said(coarse.warnings), z < 2.0) << z;
  const Results p1 = run_case(test::example_case("p1_ball_dynamics"));
  ASSERT_TRUE(p1.ball_dynamics);
  EXPECT_GT(std::abs(p1.ball_dynamics->average.drive_torque_Nm), 0.1);
  EXPECT_FALSE(unresolved_said(p1.ball_dynamics->warnings));
}

// Settle mode: blocks of average_revolutions until two consecutive blocks agree; the window is the last block. With
// an unreachable tolerance the run stops at max_revolutions and says so.
TEST(NeedleDynamics, SettleModeStopsWhenTheBlocksAgree) {
  Case c = test::example_case("p0_needle_dynamics");
  c.dynamics.settle = true;
  c.dynamics.average_revolutions = 0.25;
  c.dynamics.max_revolutions = c.dynamics.revolutions = 1.0;
  const DynamicsRun settled = run_dynamics(c);
  EXPECT_TRUE(settled.settled);
  ASSERT_GE(settled.block_heat_W.size(), 2u);
  EXPECT_LT(std::abs(settled.block_heat_W.back() / settled.block_heat_W[settled.block_heat_W.size() - 2] - 1.0), 0.01);
  const double heat = settled.average.hysteresis_W + settled.average.oil_drag_W +
                      settled.average.raceway_sliding_power_W + settled.average.needle_needle_power_W;
  EXPECT_NEAR(heat / settled.block_heat_W.back(), 1.0, 1e-12) << "the window is the last block";
  // (the drive torque's resolution warning, UnresolvedDriveTorqueIsSaidSo, is not this test's subject)
  const auto settle_warnings = [](const DynamicsRun& r) {
    return std::count_if(r.warnings.begin(), r.warnings.end(),
                         [](const std::string& w) { return w.find("did not settle") != std::string::npos; });
  };
  EXPECT_EQ(settle_warnings(settled), 0);
  c.dynamics.settle_tolerance = 1e-12;
  const DynamicsRun unsettled = run_dynamics(c);
  EXPECT_FALSE(unsettled.settled);
  EXPECT_EQ(unsettled.block_heat_W.size(), 4u);
  EXPECT_EQ(settle_warnings(unsettled), 1);
}

// The averaged dynamics as the thermal network's heat ([thermal] heat_model = "dynamics"): the window's report books
// every watt once (sources, surfaces and the total agree; the per-contact heats are the located part), it equals the
// four sources of the dynamics output, and the coupling's first iteration takes exactly that power.
TEST(NeedleDynamics, AveragedHeatFeedsTheThermalNetwork) {
  const Case c = test::example_case("p0_needle_dynamics_thermal");
  const Results r = run_case(c);
  ASSERT_TRUE(r.dynamics && r.thermal);
  const DynamicsSample& w = r.dynamics->average;
  const LossReport& heat = w.heat;
  double sources = 0.0, surfaces = 0.0, located = 0.0;
  for (const auto& [k, v] : heat.by_source_W) sources += v;
  for (const auto& [k, v] : heat.by_surface_W) surfaces += v;
  for (std::size_t j = 0; j < heat.element_inner_W.size(); ++j)
    located += heat.element_inner_W[j] + heat.element_outer_W[j];
  EXPECT_NEAR(sources / heat.total_W, 1.0, 1e-12);
  EXPECT_NEAR(surfaces / heat.total_W, 1.0, 1e-12);
  // Not located at a raceway contact: the drag (into the oil) and the needle-needle sliding.
  EXPECT_NEAR((located + w.oil_drag_W + w.needle_needle_power_W) / heat.total_W, 1.0, 1e-9);
  EXPECT_NEAR(heat.by_source_W.at("differential_sliding"), w.raceway_sliding_power_W, 1e-12);
  EXPECT_NEAR(heat.by_source_W.at("needle_needle_sliding"), w.needle_needle_power_W, 1e-12);
  EXPECT_NEAR(heat.total_W, w.hysteresis_W + w.oil_drag_W + w.raceway_sliding_power_W + w.needle_needle_power_W, 1e-9);
  ASSERT_FALSE(r.thermal->coupling.empty());
  EXPECT_NEAR(r.thermal->coupling.front().power_W / heat.total_W, 1.0, 1e-12);
  // Each further iteration re-ran the dynamics at the new temperatures: the power changes, the network converged.
  ASSERT_GE(r.thermal->coupling.size(), 2u);
  EXPECT_NE(r.thermal->coupling[1].power_W, r.thermal->coupling[0].power_W);
  EXPECT_LT(r.thermal->coupling.back().max_change_K, c.thermal.coupling_tolerance_K);
  const std::vector<double>& T = r.thermal->T_degC.front();
  EXPECT_GT(*std::max_element(T.begin(), T.end()), 40.5); // ambient and oil at 40 degC
}

namespace {
/// The P0 example over `revolutions` with the given options; returns the end state and its snapshot.
std::vector<double> run_p0_window(const Case& c, const NeedleDynamicsOptions& o, double revolutions,
                                  NeedleDynamicsSnapshot& snap, NeedleDynamicsModel** model_out = nullptr) {
  static std::unique_ptr<NeedleDynamicsModel> keep;
  const QuasiStaticResult q = solve_quasi_static(c.bearing, c.lubricant, c.operating, c.options);
  keep =
      std::make_unique<NeedleDynamicsModel>(c.bearing, c.lubricant, c.operating, c.losses.traction, o, c.options.film);
  std::vector<double> y = keep->initial_state(q);
  StiffIntegrator integ = make_dynamics_integrator(*keep, c.dynamics);
  integ.reset(0.0, y.data());
  integ.advance_to(revolutions * 2.0 * constants::pi / std::abs(c.operating.outer_speed_rad_s), y.data());
  keep->snapshot(y.data(), snap);
  if (model_out != nullptr) *model_out = keep.get();
  return y;
}
} // namespace

// P0's loading is symmetric about the mid-plane: the tilted model started untilted stays exactly untilted, and its
// planar states follow the planar model's (the planar model is the symmetric subspace, docs/theory/dynamics.md).
TEST(NeedleDynamics, TiltStaysZeroUnderSymmetricLoad) {
  // The two models integrate different state sets, so their trajectories differ by the integration error: at the
  // example's rtol 1e-5 that is tens of nm of an 8 mm radius (order 2: 32 nm, order 5: below 20 nm); at 1e-7 the
  // comparison measures the models, not the tolerance.
  Case c = test::example_case("p0_needle_dynamics");
  c.dynamics.relative_tolerance = 1e-7;
  NeedleDynamicsSnapshot tilted, planar;
  NeedleDynamicsModel* m = nullptr;
  NeedleDynamicsOptions o = c.dynamics.model;
  ASSERT_TRUE(o.tilt) << "tilt is the default";
  const std::vector<double> yt = run_p0_window(c, o, 0.1, tilted, &m);
  const NeedleDynamicsLayout lt = m->layout();
  double largest = 0.0;
  for (int j = 0; j < lt.needles; ++j)
    for (int st = 5; st < 9; ++st) largest = std::max(largest, std::abs(yt[lt.needle(j) + st]));
  EXPECT_EQ(largest, 0.0);
  o.tilt = false;
  const std::vector<double> yp = run_p0_window(c, o, 0.1, planar, &m);
  const NeedleDynamicsLayout lp = m->layout();
  double worst = 0.0;
  for (int j = 0; j < lt.needles; ++j)
    for (int st : {0, 1}) worst = std::max(worst, std::abs(yt[lt.needle(j) + st] - yp[lp.needle(j) + st]));
  EXPECT_LT(worst, 0.02e-6); // far below the ~1 um contact deflections
  EXPECT_NEAR(*std::max_element(tilted.inner_load_N.begin(), tilted.inner_load_N.end()) /
                  *std::max_element(planar.inner_load_N.begin(), planar.inner_load_N.end()),
              1.0, 1e-3);
}

// A misaligned outer ring (1 mrad in the load plane): a loaded needle between two contacts of equal stiffness (the
// Palmgren stiffness does not depend on the radius) settles at half the relative slope, each contact then carries
// the slope gamma/2 with the load centre off the mid-plane, the slices are edge-loaded, and the held ring takes a
// moment.
TEST(NeedleDynamics, MisalignedRingTiltsTheNeedlesByHalf) {
  const Case c = test::example_case("p0_needle_dynamics");
  NeedleDynamicsOptions o = c.dynamics.model;
  const double gamma = 1e-3, load_dir = c.operating.radial_load_angle_rad + constants::pi; // the ring moves so
  o.misalignment_x_rad = gamma * std::cos(load_dir);
  o.misalignment_y_rad = gamma * std::sin(load_dir);
  NeedleDynamicsSnapshot snap;
  NeedleDynamicsModel* m = nullptr;
  const std::vector<double> y = run_p0_window(c, o, 0.25, snap, &m);
  int most = 0;
  for (int j = 0; j < m->layout().needles; ++j)
    if (snap.inner_load_N[j] > snap.inner_load_N[most]) most = j;
  const double* s = &y[m->layout().needle(most)];
  const double along = (s[5] * std::cos(load_dir) + s[6] * std::sin(load_dir)) / gamma;
  const double across = (-s[5] * std::sin(load_dir) + s[6] * std::cos(load_dir)) / gamma;
  EXPECT_NEAR(along, 0.5, 0.05);
  // Skew has no elastic restraint in this model (P0's assumption 2: no skew friction moment): the off-centre traction
  // turns the needles until their neighbours stop them, so it is bounded by the set's circumferential play over the
  // distance of the needle-needle contact points, not by the misalignment.
  const double play =
      constants::pi * c.bearing.pitch_diameter_m - c.bearing.element_count * c.bearing.element_diameter_m;
  const double bound = play / (c.bearing.element_length_m / std::sqrt(3.0));
  for (int j = 0; j < m->layout().needles; ++j) EXPECT_LT(std::abs(snap.skew_rad[j]), bound) << j;
  EXPECT_LT(std::abs(across), bound / gamma);
  const std::vector<double>& q = snap.inner_slice_loads_N[most];
  ASSERT_GE(q.size(), 2u);
  EXPECT_GT(std::max(q.front(), q.back()) / std::min(q.front(), q.back()), 1.5) << "edge loading";
  double sum = 0.0;
  for (double v : q) sum += v;
  EXPECT_NEAR(sum / snap.inner_load_N[most], 1.0, 1e-9);
  EXPECT_GT(std::hypot(snap.ring_moment_x_Nm, snap.ring_moment_y_Nm), 0.0);
}

// A single needle between rigid rings (issue 6 acceptance): shaft and ring counter-rotating so that the epicyclic
// orbit speed is zero and the needle stays in the load line. Started with 10 % too little spin, it carries the radial
// load with the quasi-static (Palmgren) approaches at both contacts and spins up to pure rolling. The load line is an
// unstable equilibrium of a lone roller under a ring held by a force (the ring's potential -F.X is largest there: an
// inverted pendulum, e-folding ~2 ms here; neighbours or a cage hold a real set), so the check is at 2 ms, where the
// needle has spun up and drifted by less than 1 mrad.
TEST(NeedleDynamics, SingleNeedleCarriesTheLoadAndRollsPurely) {
  Case c = test::example_case("p0_needle_dynamics");
  c.bearing.element_count = 1;
  const double F = 500.0, w_o = c.operating.outer_speed_rad_s;
  c.operating.radial_load_N = F;
  c.operating.radial_load_angle_rad = 0.0;
  const double D = c.bearing.element_diameter_m, L = c.bearing.element_length_m, half = 0.5 * D;
  const double r_i = 0.5 * c.bearing.inner_raceway_diameter_m(), r_o = 0.5 * c.bearing.outer_raceway_diameter_m();
  c.operating.inner_speed_rad_s = -w_o * r_o / r_i; // orbit (w_i r_i + w_o r_o) / (r_i + r_o) = 0
  NeedleDynamicsModel m(c.bearing, c.lubricant, c.operating, c.losses.traction, c.dynamics.model, c.options.film);
  const int n = c.bearing.slices;
  const double Ep = reduced_modulus(c.bearing.ring_material, c.bearing.element_material);
  const double delta = lamina_approach(F / n, L, n, Ep); // each contact: n ISO/TS 16281 laminae (no R in it)
  const double pure_spin = w_o * r_o / half;
  std::vector<double> y(m.layout().size(), 0.0);
  double* s = &y[m.layout().needle(0)];
  s[0] = r_i + half - delta;
  y[0] = s[0] - (r_o - half + delta);
  s[4] = 0.9 * pure_spin;
  StiffIntegrator integ = make_dynamics_integrator(m, c.dynamics);
  integ.reset(0.0, y.data());
  integ.advance_to(2e-3, y.data());
  NeedleDynamicsSnapshot snap;
  m.snapshot(y.data(), snap);
  EXPECT_NEAR(snap.inner_load_N[0] / F, 1.0, 0.005);
  EXPECT_NEAR(snap.outer_load_N[0] / F, 1.0, 0.005);
  EXPECT_NEAR(-y[0] / (2.0 * delta), 1.0, 0.01) << "ring displacement = both approaches";
  EXPECT_NEAR(s[4] / pure_spin, 1.0, 1e-3);
  EXPECT_LT(std::abs(std::atan2(s[1], s[0])), 1e-3) << "still in the load line";
  EXPECT_LT(std::abs(snap.inner_sliding_m_s[0]), 2e-5 * std::abs(w_o) * r_o); // against 6.7 m/s surface speed
  EXPECT_LT(std::abs(snap.outer_sliding_m_s[0]), 2e-5 * std::abs(w_o) * r_o);
}

// With no radial load at 16 000 r/min the needles ride on the outer raceway, pressed by their centrifugal force:
// the window's minimum inner film is over no loaded contact, reads 0, and the run says what that 0 means. At P0's
// test load both raceways carry, and nothing is said.
TEST(NeedleDynamics, SaysWhenARacewayCarriedNothingInTheWindow) {
  const auto warned = [](const DynamicsRun& run, const std::string& raceway) {
    for (const std::string& w : run.warnings)
      if (w.find("touched the " + raceway + " raceway") != std::string::npos) return true;
    return false;
  };
  Case c = test::example_case("p0_needle_dynamics");
  const DynamicsRun loaded = run_dynamics(c);
  EXPECT_GT(loaded.average.min_inner_film_m, 0.0);
  EXPECT_FALSE(warned(loaded, "inner"));
  EXPECT_FALSE(warned(loaded, "outer"));
  c.operating.radial_load_N = 0.0;
  c.operating.outer_speed_rad_s = 16000.0 * constants::rpm_to_rad_per_s;
  const DynamicsRun free = run_dynamics(c);
  EXPECT_EQ(free.average.min_inner_film_m, 0.0);
  EXPECT_TRUE(warned(free, "inner"));
  EXPECT_FALSE(warned(free, "outer"));
}
