#pragma once
// Local (per contact, per slice) heat generation models of the papers (docs/theory/losses.md).
#include "rbsim/losses/loss_context.hpp"

namespace rbsim {

/// P2 (spindle bearings): Musial rolling friction (eq. 2, f_k a length), spin (eq. 3) with the kinematic spin
/// speed, Palmgren viscous moment (eq. 4). Ball bearings.
LossReport p2_spindle_losses(const LossContext& c);

/// P0 (needle bearing), evaluated on the quasi-static state: elastic hysteresis per slice (Johnson rolling
/// resistance, replacing eq. 14), differential sliding (eq. 16: zero in pure rolling), oil drag of the needles
/// (eq. 17 as read in MODELS.md), needle-needle sliding (eq. 18: needs the dynamics, zero here). Roller bearings.
LossReport p0_needle_losses(const LossContext& c);

/// Johnson (Contact Mechanics, eq. 9.18/9.19) rolling resistance of one contact with hysteresis loss factor xi:
/// line contact of load q and half-width b: F = (2/(3 pi)) xi q b / R; point contact: F = (3/16) xi Q a_r / R
/// with a_r the semi-axis in the rolling direction.
double hysteresis_rolling_resistance_line(double xi, double load_N, double half_width_m, double radius_m);
double hysteresis_rolling_resistance_point(double xi, double load_N, double rolling_semi_axis_m, double radius_m);

/// Drag coefficient of a cylinder in cross-flow, White (Viscous Fluid Flow, 1991): C_d = 1 + 10 Re^(-2/3),
/// 1 <= Re <= 2e5.
double cylinder_drag_coefficient(double reynolds);

} // namespace rbsim
