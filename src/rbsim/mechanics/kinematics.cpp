#include "rbsim/mechanics/kinematics.hpp"

#include <cmath>

#include <Eigen/Dense>

namespace rbsim {

BallKinematics ball_kinematics(double wi, double wo, double D, double Rc, ContactNormal ni, ContactNormal no,
                               RaceControl control, double J) {
  // Unknowns (omega_m, w_xi, w_eta): ball angular velocity w in the cage frame, ring k turns at (omega_k - omega_m).
  // Rolling at contact k (radius r_k of the contact point):  omega_m r_k + (D/2)(w_xi n_eta - w_eta n_xi) = omega_k r_k
  // No spin at the controlling contact c:                     omega_m n_xi + w_xi n_xi + w_eta n_eta = omega_c n_xi
  const double ri = Rc + 0.5 * D * ni.n_eta;
  const double ro = Rc + 0.5 * D * no.n_eta;
  Eigen::Matrix3d A;
  Eigen::Vector3d b;
  A.row(0) << ri, 0.5 * D * ni.n_eta, -0.5 * D * ni.n_xi;
  b[0] = wi * ri;
  A.row(1) << ro, 0.5 * D * no.n_eta, -0.5 * D * no.n_xi;
  b[1] = wo * ro;
  const auto spin_row = [&](ContactNormal n, double w) {
    A.row(2) << n.n_xi, n.n_xi, n.n_eta;
    b[2] = w * n.n_xi;
  };
  if (control == RaceControl::outer) {
    spin_row(no, wo);
  } else if (control == RaceControl::inner) {
    spin_row(ni, wi);
  } else {
    // Equal and opposite spin shares: sum of the two spin conditions.
    A.row(2) << ni.n_xi + no.n_xi, ni.n_xi + no.n_xi, ni.n_eta + no.n_eta;
    b[2] = wi * ni.n_xi + wo * no.n_xi;
  }
  BallKinematics k;
  // Closed-form 3x3 solve (Cramer): this runs inside every ball-equilibrium residual.
  Eigen::Vector3d x;
  const double det = A.determinant();
  if (std::abs(det) > 1e-14 * A.cwiseAbs().maxCoeff() * A.cwiseAbs().maxCoeff() * A.cwiseAbs().maxCoeff()) {
    x = A.inverse() * b;
  } else {
    // Pure radial contacts with no axial components: spin axis parallel to the bearing axis.
    const double a00 = ri, a01 = 0.5 * D * ni.n_eta, a10 = ro, a11 = 0.5 * D * no.n_eta;
    const double d2 = a00 * a11 - a01 * a10;
    x = Eigen::Vector3d((wi * ri * a11 - a01 * wo * ro) / d2, (a00 * wo * ro - a10 * wi * ri) / d2, 0.0);
  }
  k.cage_speed_rad_s = x[0];
  k.spin_axial_rad_s = x[1];
  k.spin_radial_rad_s = x[2];
  // Spin and roll of the ball relative to ring k (which turns about xi at w - omega_m in the cage frame).
  const auto spin_and_roll = [&](ContactNormal n, double w, double* spin, double* roll) {
    const double rel_xi = x[1] - (w - x[0]);
    const double rel_eta = x[2];
    *spin = rel_xi * n.n_xi + rel_eta * n.n_eta;
    *roll = std::abs(rel_xi * n.n_eta - rel_eta * n.n_xi);
    return *roll > 1e-12 ? *spin / *roll : 0.0;
  };
  k.spin_to_roll_inner = spin_and_roll(ni, wi, &k.spin_inner_rad_s, &k.roll_inner_rad_s);
  k.spin_to_roll_outer = spin_and_roll(no, wo, &k.spin_outer_rad_s, &k.roll_outer_rad_s);
  k.entrainment_inner_m_s = std::abs((wi - x[0]) * ri);
  k.entrainment_outer_m_s = std::abs((wo - x[0]) * ro);
  k.gyroscopic_moment_Nm = J * x[0] * x[2];
  return k;
}

double BallKinematics::pitch_angle_rad() const { return std::atan2(spin_radial_rad_s, spin_axial_rad_s); }

RollerKinematics roller_kinematics(double wi, double wo, double D, double dm) {
  const double g = D / dm;
  RollerKinematics k;
  k.cage_speed_rad_s = 0.5 * ((1.0 - g) * wi + (1.0 + g) * wo);
  k.roller_speed_rad_s = 0.5 * dm / D * (1.0 - g * g) * (wo - wi);
  k.entrainment_m_s = std::abs(0.5 * dm * (1.0 - g) * (wi - k.cage_speed_rad_s));
  return k;
}

} // namespace rbsim
