#pragma once
// Rolling kinematics from the raceway speeds (docs/theory/kinematics.md). Either ring may rotate.
// The plane (xi, eta) is the axial-radial plane through an element centre; t = e_xi x e_eta is tangential.
namespace rbsim {

enum class RaceControl { outer, inner, none };

/// A ball's contact with a ring: unit normal from the ball centre to the contact point, in (xi, eta).
struct ContactNormal {
  double n_xi = 0.0;
  double n_eta = 0.0;
};

struct BallKinematics {
  double cage_speed_rad_s = 0.0;   ///< omega_m, orbital speed of the ball centre
  double spin_axial_rad_s = 0.0;   ///< ball angular velocity in the cage frame, xi component
  double spin_radial_rad_s = 0.0;  ///< eta component
  double spin_to_roll_inner = 0.0; ///< omega_spin / omega_roll at the inner contact
  double spin_to_roll_outer = 0.0;
  double spin_inner_rad_s = 0.0; ///< spin of the ball relative to the inner ring about the contact normal
  double spin_outer_rad_s = 0.0;
  double roll_inner_rad_s = 0.0; ///< magnitude of the ball's rolling angular velocity relative to the inner ring
  double roll_outer_rad_s = 0.0;
  double entrainment_inner_m_s = 0.0; ///< rolling (entrainment) speed at the inner contact centre
  double entrainment_outer_m_s = 0.0;
  /// Gyroscopic moment J omega_m omega_eta about the tangential axis, the contacts must supply it (N m).
  double gyroscopic_moment_Nm = 0.0;
  /// beta, angle of the ball's rotation axis to the bearing axis.
  [[nodiscard]] double pitch_angle_rad() const;
};

/// Pure rolling at both contact centres plus zero spin at the controlling raceway (Jones 1960 race control).
/// For RaceControl::none the pitch angle follows the minimum-spin assumption of equal spin at both contacts.
/// `centre_radius_m` is the distance of the ball centre from the bearing axis.
BallKinematics ball_kinematics(double inner_speed_rad_s, double outer_speed_rad_s, double ball_diameter_m,
                               double centre_radius_m, ContactNormal inner, ContactNormal outer, RaceControl control,
                               double ball_inertia_kg_m2);

struct RollerKinematics {
  double cage_speed_rad_s = 0.0;   ///< omega_c = ((1-gamma) omega_i + (1+gamma) omega_o)/2
  double roller_speed_rad_s = 0.0; ///< about its own axis, in the cage frame
  double entrainment_m_s = 0.0;    ///< equal at both raceways in pure rolling
};

RollerKinematics roller_kinematics(double inner_speed_rad_s, double outer_speed_rad_s, double roller_diameter_m,
                                   double pitch_diameter_m);

} // namespace rbsim
