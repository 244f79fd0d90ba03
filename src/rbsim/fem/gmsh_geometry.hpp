#pragma once
// Geometry and meshes of bearings built with the Gmsh C++ API on its OpenCASCADE kernel from the case's dimensions
// (docs/theory/fem.md, "Geometry"): no CAD file is needed. Physical groups name every body and surface so that the
// boundary conditions are assigned by name.
#include <string>
#include <vector>

#include "rbsim/fem/heat_problem.hpp"

namespace rbsim::fem {

/// How a needle-raceway contact's film enters the model (docs/theory/fem.md, "Geometry" and "Contact layers").
enum class ContactFilm {
  layer, ///< not meshed: the needle's flat (surface "inner_contact_J"/"outer_contact_J") faces the raceway across a
         ///< gap of the film thickness, coupled by a gap layer (Problem::gaps)
  body   ///< a meshed film body of the film thickness between the flat and the raceway
};

/// Cross-section of a full-complement needle (or roller) bearing: solid shaft, every needle, the outer ring. Each
/// needle-raceway contact is a flat of the needle of the contact width 2b (from the mechanics), an arc concentric
/// with the raceway the film thickness off it; the film between them - a gap layer or a thin body - carries the
/// contact's heat and the oil film's conductance (docs/theory/fem.md, "Geometry").
struct NeedleSectionSpec {
  double shaft_radius_m = 0.0, pitch_radius_m = 0.0, needle_diameter_m = 0.0;
  double outer_raceway_radius_m = 0.0, outer_radius_m = 0.0;
  int needles = 0;
  std::vector<double> inner_half_width_m, outer_half_width_m; ///< Hertz b per needle (0 or absent: the floor)
  double min_half_width_m = 5e-6;                             ///< meshing floor for unloaded contacts
  double size_m = 0.4e-3;                                     ///< element size away from the contacts
  double film_thickness_m = 2e-6; ///< modelled thickness t of the contact films (conductivity scaled to it)
  ContactFilm film = ContactFilm::body;
  double length_m = 0.0;       ///< > 0: the section extruded to a 3D model of this axial length (hexahedra)
  int layers = 16;             ///< axial element layers of the 3D model
  double ring_length_m = 0.0;  ///< 3D: outer ring width, centred on the needles (0 or less: the needle length)
  double shaft_length_m = 0.0; ///< 3D: shaft length, centred on the needles (0 or less: the needle length)
};

/// Names of the section's bodies and surfaces: bodies "shaft", "needles", "outer_ring" and, with film bodies,
/// "inner_contact_J" and "outer_contact_J" (J = 0 .. Z-1, needle J at azimuth 2 pi J / Z from +x); surfaces
/// "shaft_surface", "needle_surface", "outer_raceway", "outer_surface", with film bodies "contact_sides" (the films'
/// short sides), with film layers the needles' flats "inner_contact_J" and "outer_contact_J", and, in 3D, "end_faces"
/// (every face of constant z) and "shaft_ends" (the shaft's surface beyond the needles, if longer).
struct NeedleSection {
  Mesh mesh;
  /// Film bodies: their area (m^2, 2D) or volume (m^3, 3D); film layers: the flat's length (2D) or area (3D), of the
  /// geometry (heat densities use the meshed Mesh::body_measure / boundary_measure).
  std::vector<double> inner_contact_size, outer_contact_size;
  std::size_t nodes = 0;
  double mesh_s = 0.0; ///< geometry and meshing wall time
};

/// Every surface name a needle section or its 3D model can have (a given mesh has a subset).
const std::vector<std::string>& needle_section_surface_names();

/// Builds and meshes the section (quadrilaterals in 2D by recombination, hexahedra by extrusion in 3D), the mesh taken
/// from Gmsh's memory. Throws InputError for inconsistent dimensions.
NeedleSection needle_bearing_section(const NeedleSectionSpec& spec);

} // namespace rbsim::fem
