#include "rbsim/losses/heat_placement.hpp"

#include <cmath>
#include <sstream>

#include "rbsim/core/errors.hpp"

namespace rbsim {

namespace {

double surface_W(const LossReport& r, Surface s) {
  const auto it = r.by_surface_W.find(to_string(s));
  return it != r.by_surface_W.end() ? it->second : 0.0;
}

/// The per-element heats of one raceway: each element's located heat plus an equal share of what is not located.
std::vector<double> spread(const std::vector<double>& located, double raceway_W) {
  std::vector<double> out = located;
  if (out.empty()) return out;
  double sum = 0.0;
  for (double w : out) sum += w;
  const double share = (raceway_W - sum) / static_cast<double>(out.size());
  for (double& w : out) w += share;
  return out;
}

} // namespace

HeatPlacement place_heat(const LossReport& r) {
  HeatPlacement p;
  const double oil = surface_W(r, Surface::oil);
  p.inner_contacts_W = surface_W(r, Surface::inner_raceway) + 0.5 * oil;
  p.outer_contacts_W = surface_W(r, Surface::outer_raceway) + 0.5 * oil;
  p.elements_W = surface_W(r, Surface::rolling_elements) + surface_W(r, Surface::cage);
  double booked = 0.0;
  for (const auto& [name, w] : r.by_surface_W) booked += w;
  if (std::abs(booked - r.total_W) > 1e-9 * std::max(1.0, std::abs(r.total_W)) ||
      std::abs(p.total_W() - r.total_W) > 1e-9 * std::max(1.0, std::abs(r.total_W))) {
    std::ostringstream os;
    os << "loss model '" << r.model << "' books " << booked << " W to its surfaces but totals " << r.total_W
       << " W: heat would be lost on its way to the thermal stage";
    throw ModelError(os.str());
  }
  p.inner_per_element_W = spread(r.element_inner_W, p.inner_contacts_W);
  p.outer_per_element_W = spread(r.element_outer_W, p.outer_contacts_W);
  return p;
}

} // namespace rbsim
