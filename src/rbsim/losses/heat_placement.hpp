#pragma once
// Where a loss model's heat enters the thermal stages (docs/theory/heat_placement.md). A loss model books every watt
// to the surface where it is generated (LossReport::by_surface_W); this is the one translation of those surfaces into
// the places a network or an FEM model has, shared by all of them, so that no stage re-splits a model's allocation:
//
//   inner_raceway, outer_raceway  heat generated at that raceway's contacts: H_i, H_e. The stages share a contact's
//                                 heat between ring and element by their contact rule (networks 1:1, P1 eq. 26-28 and
//                                 P0 sec. 4; FEM: in the contact film or band).
//   rolling_elements, cage        heat generated in the elements and at the cage (needle-needle and pocket sliding,
//                                 the cage's land film): into the elements. No stage has a cage node; the cage runs in
//                                 the oil between the elements.
//   oil                           heat generated in the lubricant inside the bearing (churning, drag, Palmgren's M0):
//                                 shared equally by the two raceways' contacts, where that lubricant is sheared (P2
//                                 sec. 2.3 for the viscous moment).
//
// The per-element heats add the unlocated share of each raceway (a model's raceway heat not tied to one contact, and
// the oil's half) equally over the elements, so that they sum to H_i and H_e.
#include <vector>

#include "rbsim/losses/loss_report.hpp"

namespace rbsim {

struct HeatPlacement {
  double inner_contacts_W = 0.0;                                ///< H_i
  double outer_contacts_W = 0.0;                                ///< H_e
  double elements_W = 0.0;                                      ///< into the rolling elements directly
  std::vector<double> inner_per_element_W, outer_per_element_W; ///< sum to H_i and H_e (empty without elements)
  [[nodiscard]] double total_W() const { return inner_contacts_W + outer_contacts_W + elements_W; }
};

/// The placement of a report's heat. Throws ModelError if its surfaces do not add up to its total (a model that books
/// heat to no surface), so that no watt can be lost on the way to a thermal stage.
HeatPlacement place_heat(const LossReport& losses);

} // namespace rbsim
