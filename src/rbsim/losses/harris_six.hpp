#pragma once
// Harris's six-component friction model of ball bearings (Harris & Kotzalas, Advanced Concepts of Bearing
// Technology, 2006, ch. on friction; used by P1 sec. 2.3): elastic hysteresis, differential sliding, spin,
// ball-cage (pocket) friction, cage-land friction, viscous drag of the balls (docs/theory/losses.md).
#include "rbsim/losses/loss_context.hpp"

namespace rbsim {

LossReport harris_six_losses(const LossContext& c);

/// Differential-sliding power of one ball-raceway contact: traction mu(v) times the sliding velocity
/// v(y) = omega_roll (y_r^2 - y^2) / (2 R_d) across the major axis (-a..a), with the line load
/// q(y) = Q 3/(4a) (1 - y^2/a^2) and the rolling lines +-y_r placed so that the net tangential force vanishes.
/// Returns the power (W); `rolling_line` receives y_r / a.
double differential_sliding_power(const TractionModel& traction, TractionState state, double Q, double a,
                                  double omega_roll, double deformed_radius, double* rolling_line = nullptr);

/// Drag coefficient of a sphere, White (Viscous Fluid Flow, 1991): C_d = 24/Re + 6/(1 + sqrt(Re)) + 0.4.
double sphere_drag_coefficient(double reynolds);

} // namespace rbsim
