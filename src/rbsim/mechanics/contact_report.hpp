#pragma once
// Turns a solved contact (load, geometry, entrainment speed) into its Hertz and EHL report.
#include "rbsim/mechanics/quasi_static.hpp"

namespace rbsim {

struct LubricationState {
  double viscosity_Pa_s = 0.0;
  double pressure_viscosity_per_Pa = 0.0;
  double thermal_conductivity_W_per_mK = 0.0;
  double temperature_viscosity_per_K = 0.0;
};

LubricationState lubrication_state(const Lubricant& lub, double T_K);

/// Ball-raceway contact: curvature radii Rx (rolling) and Ry (groove), load Q, entrainment u.
ContactReport report_point_contact(double Q, double contact_angle, double Rx, double Ry, double reduced_modulus,
                                   double entrainment, double roughness_element, double roughness_raceway,
                                   const LubricationState& lub, const QuasiStaticOptions& options);

/// Roller-raceway contact from slice loads (slice length ls), effective radius Rx.
ContactReport report_line_contact(const double* slice_loads, int slices, double slice_length, double Rx,
                                  double reduced_modulus, double entrainment, double roughness_element,
                                  double roughness_raceway, const LubricationState& lub,
                                  const QuasiStaticOptions& options);

} // namespace rbsim
