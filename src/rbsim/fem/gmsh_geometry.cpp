#include "rbsim/fem/gmsh_geometry.hpp"

#include "rbsim/fem/gmsh_session.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "rbsim/core/constants.hpp"
#include "rbsim/core/errors.hpp"

namespace rbsim::fem {

namespace {

enum Tag { shaft = 1, needles = 2, outer_ring = 3, first_contact = 10 };
enum SurfaceTag {
  shaft_surface = 1,
  needle_surface = 2,
  outer_raceway = 3,
  outer_surface = 4,
  end_faces = 5,
  contact_sides = 6,
  shaft_ends = 7
};

} // namespace

namespace {

/// The point half-way along a curve's (across a face's) parametrisation: on the entity, unlike its bounding box's
/// centre, which an arc's sag moves off it (by b^2 / 4r, a quarter of the film thickness from b ~ 120 um).
std::array<double, 3> middle_of(int dim, int tag) {
  std::vector<double> low, high, middle, xyz;
  gmsh::model::getParametrizationBounds(dim, tag, low, high);
  for (std::size_t k = 0; k < low.size(); ++k) middle.push_back(0.5 * (low[k] + high[k]));
  gmsh::model::getValue(dim, tag, middle, xyz);
  return {xyz.at(0), xyz.at(1), xyz.at(2)};
}

/// The centre (u, v) of the circle through the corners (x1, y1) of the inner flat and (x2, y2) of the outer one
/// (needle frame: u radial, v tangential, y1, y2 < 0 on the needle's - side) whose extreme point on that side is
/// v = -B: (x - u)^2 + (y - v)^2 = (v + B)^2 at both corners, a quadratic in u whose root between x1 and x2 is taken.
std::pair<double, double> side_circle_centre(double x1, double y1, double x2, double y2, double B) {
  const double q2 = y2 - y1, q1 = 2.0 * (x2 * (B + y1) - x1 * (B + y2));
  const double q0 = (x1 * x1 + y1 * y1 - B * B) * (B + y2) - (x2 * x2 + y2 * y2 - B * B) * (B + y1);
  double u = 0.0;
  if (std::abs(q2) <= 1e-12 * std::abs(q1)) {
    u = -q0 / q1; // equal corners: the centre on the needle's axis
  } else {
    const double root = std::sqrt(std::max(0.0, q1 * q1 - 4.0 * q2 * q0));
    // The root of smaller magnitude, written without cancellation.
    u = 2.0 * q0 / (-q1 - std::copysign(root, q1));
  }
  const double v = ((x1 - u) * (x1 - u) + y1 * y1 - B * B) / (2.0 * (B + y1));
  return {u, v};
}

/// Geometry, physical groups and mesh inside one Gmsh session, the mesh taken from memory.
NeedleSection build_section(const NeedleSectionSpec& s) {
  const auto t0 = std::chrono::steady_clock::now();
  const double ri = s.shaft_radius_m, ro = s.outer_raceway_radius_m, R = s.outer_radius_m, D = s.needle_diameter_m;
  const int Z = s.needles;
  if (!(ri > 0.0 && ro > ri && R > ro && D > 0.0 && Z >= 1))
    throw InputError("bearing", "the section needs 0 < shaft radius < outer raceway radius < outer radius and needles");
  if (!(ro - ri >= D - 1e-12))
    throw InputError("bearing.radial_clearance", "the needles do not fit between the raceways");
  if (Z > 1 && 2.0 * s.pitch_radius_m * std::sin(constants::pi / Z) < D)
    throw InputError("bearing.pitch_diameter", "the needles overlap on the pitch circle");
  if (!(s.film_thickness_m > 0.0 && s.film_thickness_m < 0.05 * D))
    throw InputError("fem.film_thickness", "must be positive and small against the needle");
  const int contacts = first_contact + 2 * Z;
  if (contacts > 250) throw InputError("bearing.element_count", "at most 120 rolling elements in a section");
  GmshSession session;
  namespace occ = gmsh::model::occ;
  gmsh::model::add("needle_section");
  const double t = s.film_thickness_m;
  const auto b_of = [&](const std::vector<double>& v, int j) {
    return std::max(s.min_half_width_m, j < static_cast<int>(v.size()) ? v[j] : 0.0);
  };
  const int shaft_disk = occ::addDisk(0.0, 0.0, 0.0, ri, ri);
  const int ring_outer = occ::addDisk(0.0, 0.0, 0.0, R, R);
  const int ring_bore = occ::addDisk(0.0, 0.0, 0.0, ro, ro);
  gmsh::vectorpair out;
  std::vector<gmsh::vectorpair> map;
  occ::cut({{2, ring_outer}}, {{2, ring_bore}}, out, map);
  const int ring = out.at(0).second;
  const bool film_bodies = s.film == ContactFilm::body;
  gmsh::vectorpair tools, raceway_marks;
  double b_min = 1e9, b_max = 0.0;
  // Each needle's outline (docs/theory/fem.md, "Geometry"): two flats, arcs concentric with the raceways the film
  // thickness t off them (a film of uniform thickness at any width: a straight flat's ends would come b^2 / 2r
  // closer to the concave outer raceway and cross it from b ~ 190 um), joined by two circular sides that reach
  // the needle's half-size B across the pitch circle and no further (a loaded needle does not swell into its
  // neighbours: a circle through all four corners grew by (b_i^2 + b_o^2) / 4 Rn and overlapped them from ~95 um).
  const double a_in = ri + t, a_out = ro - t; // the flats' radii
  const double B = std::min(0.5 * (a_out - a_in), 0.5 * D);
  const int axis = occ::addPoint(0.0, 0.0, 0.0);
  const auto at = [](double radius, double angle) {
    return occ::addPoint(radius * std::cos(angle), radius * std::sin(angle), 0.0);
  };
  for (int j = 0; j < Z; ++j) {
    const double psi = 2.0 * constants::pi * j / Z, c = std::cos(psi), sn = std::sin(psi);
    const double bi = b_of(s.inner_half_width_m, j), bo = b_of(s.outer_half_width_m, j);
    b_min = std::min({b_min, bi, bo}), b_max = std::max({b_max, bi, bo});
    if (!(bi < 0.25 * D && bo < 0.25 * D)) {
      std::ostringstream why;
      why << "the contact half-width " << std::max(bi, bo) * 1e6 << " um of needle " << j
          << " is over a quarter of the needle diameter (" << 0.25 * D * 1e6
          << " um): a load beyond what the section's flattened needles represent";
      throw InputError("fem.contact_width", why.str());
    }
    const double alpha = bi / a_in, beta = bo / a_out; // the flats' half-angles (arc half-lengths b)
    const int in_minus = at(a_in, psi - alpha), in_plus = at(a_in, psi + alpha);
    const int out_minus = at(a_out, psi - beta), out_plus = at(a_out, psi + beta);
    // The sides' centres in the needle's frame (u radial from its centre, v tangential), mirrored for the + side.
    const double u0 = 0.5 * (a_in + a_out);
    const auto [uc, vc] = side_circle_centre(a_in * std::cos(alpha) - u0, -a_in * std::sin(alpha),
                                             a_out * std::cos(beta) - u0, -a_out * std::sin(beta), B);
    const auto point = [&](double u, double v) { return occ::addPoint(u * c - v * sn, u * sn + v * c, 0.0); };
    // Counter-clockwise (a clockwise loop gives inverted cells).
    const int loop = occ::addCurveLoop(
        {occ::addCircleArc(in_plus, axis, in_minus), occ::addCircleArc(in_minus, point(u0 + uc, vc), out_minus),
         occ::addCircleArc(out_minus, axis, out_plus), occ::addCircleArc(out_plus, point(u0 + uc, -vc), in_plus)});
    tools.push_back({2, occ::addPlaneSurface({loop})});
    if (film_bodies) {
      // Films: the annular sectors between each flat and the raceway under it (exact conformity on both sides).
      for (const auto& [r_flat, r_race, half_angle] : {std::tuple{a_in, ri, alpha}, std::tuple{a_out, ro, beta}}) {
        const int f0 = at(r_flat, psi - half_angle), f1 = at(r_flat, psi + half_angle);
        const int r0 = at(r_race, psi - half_angle), r1 = at(r_race, psi + half_angle);
        const int film = occ::addCurveLoop({occ::addCircleArc(r0, axis, r1), occ::addLine(r1, f1),
                                            occ::addCircleArc(f1, axis, f0), occ::addLine(f0, r0)});
        tools.push_back({2, occ::addPlaneSurface({film})});
      }
    } else {
      // Film layers: the raceway under each flat (its radial projection) split off by points on the circles.
      for (const auto& [radius, half_angle] : {std::pair{ri, alpha}, std::pair{ro, beta}})
        for (const double side : {-1.0, 1.0}) raceway_marks.push_back({0, at(radius, psi + side * half_angle)});
    }
  }
  // Shared boundaries: one conforming mesh over all bodies.
  // The marks after the needles and films, so that the fragment map's pieces keep their indices.
  tools.insert(tools.end(), raceway_marks.begin(), raceway_marks.end());
  occ::fragment({{2, shaft_disk}, {2, ring}}, tools, out, map);
  occ::synchronize();
  const auto pieces = [&](std::size_t k) {
    std::vector<int> v;
    for (const auto& [dim, tag] : map.at(k)) v.push_back(tag);
    return v;
  };
  const std::vector<int> shaft_surfaces = pieces(0), ring_surfaces = pieces(1);
  std::vector<int> needle_surfaces;
  const int per_needle = film_bodies ? 3 : 1;
  std::vector<std::vector<int>> inner_films(Z), outer_films(Z);
  for (int j = 0; j < Z; ++j) {
    for (int tag : pieces(2 + per_needle * j)) needle_surfaces.push_back(tag);
    if (!film_bodies) continue;
    inner_films[j] = pieces(3 + 3 * j);
    outer_films[j] = pieces(4 + 3 * j);
  }
  NeedleSection result;
  // Film layers: the needles' flats, told from their sides by where their middle lies - the film thickness off the
  // raceway, on the needle's axis (contact_of: the flat's physical tag, 0 for the sides).
  const double step = 2.0 * constants::pi / Z; // needle J at azimuth J step
  const auto nearest_needle = [&](const double centre[2]) {
    return static_cast<int>(std::lround(std::atan2(centre[1], centre[0]) / step) % Z + Z) % Z;
  };
  const auto contact_of = [&](const double centre[2]) {
    const double radius = std::hypot(centre[0], centre[1]);
    const bool inner = std::abs(radius - (ri + t)) < 0.25 * t, outer = std::abs(radius - (ro - t)) < 0.25 * t;
    if (!inner && !outer) return 0;
    return first_contact + (inner ? 0 : Z) + nearest_needle(centre);
  };
  // Film layers: the raceway under contact k, between two marks (0 elsewhere): its centre within the flat's angle.
  const auto raceway_under = [&](const double centre[2], bool inner) {
    if (std::hypot(centre[0], centre[1]) < 0.9 * (inner ? ri : ro)) return 0;
    const int j = nearest_needle(centre);
    const double off = std::remainder(std::atan2(centre[1], centre[0]) - step * j, 2.0 * constants::pi);
    const double b = b_of(inner ? s.inner_half_width_m : s.outer_half_width_m, j);
    return std::abs(off) < std::atan2(b, inner ? ri + t : ro - t) ? first_contact + 2 * Z + (inner ? 0 : Z) + j : 0;
  };
  std::vector<std::vector<double>> flats(2 * Z); // film layers: the flat curves of each contact
  if (!film_bodies)
    for (int tag : needle_surfaces) {
      gmsh::vectorpair boundary;
      gmsh::model::getBoundary({{2, tag}}, boundary, false, false, false);
      for (const auto& [d, c] : boundary)
        if (const int k = contact_of(middle_of(1, std::abs(c)).data()); k != 0)
          flats[k - first_contact].push_back(std::abs(c));
    }
  // Sizes at the contacts, growing to size_m over ~20 contact widths. Film bodies: the film thickness; film layers:
  // half the narrowest loaded contact's half-width on both sides of the gap (4 elements across a contact), the floor
  // itself at unloaded contacts (2 across their 10 um flat, which at high speed carries a share of the oil's heat:
  // 4 times the floor under-resolved the films' peak by 0.4 K at 300 N, 12 000 rpm). Halving both moved the P0
  // section's field by < 0.05 K (docs/theory/fem.md, "Contact layers").
  const auto refine_near = [&](const std::vector<double>& curves, double size_min, double dist_min, double dist_max) {
    const int distance = gmsh::model::mesh::field::add("Distance");
    gmsh::model::mesh::field::setNumbers(distance, "CurvesList", curves);
    gmsh::model::mesh::field::setNumber(distance, "NumPointsPerCurve", 40); // Gmsh 4.8 name
    const int threshold = gmsh::model::mesh::field::add("Threshold");
    gmsh::model::mesh::field::setNumber(threshold, "InField", distance);
    gmsh::model::mesh::field::setNumber(threshold, "SizeMin", size_min);
    gmsh::model::mesh::field::setNumber(threshold, "SizeMax", s.size_m);
    gmsh::model::mesh::field::setNumber(threshold, "DistMin", dist_min);
    gmsh::model::mesh::field::setNumber(threshold, "DistMax", dist_max);
    return static_cast<double>(threshold);
  };
  if (film_bodies) {
    std::vector<double> film_curves;
    for (int j = 0; j < Z; ++j)
      for (const auto* films : {&inner_films[j], &outer_films[j]})
        for (int tag : *films) {
          gmsh::vectorpair boundary;
          gmsh::model::getBoundary({{2, tag}}, boundary, false, false, false);
          for (const auto& [dim, c] : boundary) film_curves.push_back(static_cast<double>(c));
        }
    gmsh::model::mesh::field::setAsBackgroundMesh(static_cast<int>(
        refine_near(film_curves, std::min(2.0 * t, 0.5 * b_min), t, 20.0 * b_max + 10.0 * s.size_m * 0.1)));
  } else {
    // Two groups, loaded and unloaded contacts (one field per contact makes Gmsh's size queries 50 times dearer).
    std::vector<double> curves[2];
    double b_low[2] = {1e9, 1e9}, b_high[2] = {0.0, 0.0};
    for (int k = 0; k < 2 * Z; ++k) {
      if (flats[k].size() != 1)
        throw ModelError("fem: contact " + std::to_string(k) + " of the section has " +
                         std::to_string(flats[k].size()) + " flat curves, not one");
      const std::vector<double>& half_widths = k < Z ? s.inner_half_width_m : s.outer_half_width_m;
      const int loaded = k % Z < static_cast<int>(half_widths.size()) && half_widths[k % Z] > s.min_half_width_m;
      const double b = b_of(half_widths, k % Z);
      curves[loaded].push_back(flats[k].front());
      b_low[loaded] = std::min(b_low[loaded], b), b_high[loaded] = std::max(b_high[loaded], b);
    }
    std::vector<double> thresholds;
    for (const int loaded : {0, 1})
      if (!curves[loaded].empty())
        thresholds.push_back(
            refine_near(curves[loaded], loaded ? 0.5 * b_low[1] : b_low[0], 0.0, 20.0 * b_high[loaded] + s.size_m));
    const int smallest = gmsh::model::mesh::field::add("Min");
    gmsh::model::mesh::field::setNumbers(smallest, "FieldsList", thresholds);
    gmsh::model::mesh::field::setAsBackgroundMesh(smallest);
  }
  gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
  gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);

  // Body of each surface.
  std::map<int, int> body_of; // entity tag -> physical tag
  for (int tag : shaft_surfaces) body_of[tag] = shaft;
  for (int tag : ring_surfaces) body_of[tag] = outer_ring;
  for (int tag : needle_surfaces) body_of[tag] = needles;
  for (int j = 0; j < Z; ++j) {
    for (int tag : inner_films[j]) body_of[tag] = first_contact + j;
    for (int tag : outer_films[j]) body_of[tag] = first_contact + Z + j;
  }
  // Films overlap both neighbours' fragment maps: a film piece wins over shaft, ring and needle.
  std::map<int, int> body; // final: entity (surface in 2D, volume in 3D) -> physical tag
  for (const auto& [tag, phys] : body_of) {
    auto [it, fresh] = body.try_emplace(tag, phys);
    if (!fresh && phys >= first_contact) it->second = phys;
  }
  // The geometry and its mesh are the section's; a 3D model is that mesh extruded (Mesh::extruded) below.
  constexpr int dim = 2;
  std::map<int, std::vector<int>> groups;
  for (const auto& [tag, phys] : body) groups[phys].push_back(tag);
  const auto name_of_body = [&](int phys) {
    if (phys == shaft) return std::string("shaft");
    if (phys == needles) return std::string("needles");
    if (phys == outer_ring) return std::string("outer_ring");
    const int j = (phys - first_contact) % Z;
    return std::string(phys - first_contact < Z ? "inner_contact_" : "outer_contact_") + std::to_string(j);
  };
  for (const auto& [phys, tags] : groups) {
    gmsh::model::addPhysicalGroup(dim, tags, phys);
    gmsh::model::setPhysicalName(dim, phys, name_of_body(phys));
  }
  // External surfaces by their body and radius.
  std::map<int, std::vector<int>> surfaces;
  gmsh::vectorpair boundary_entities;
  gmsh::model::getEntities(boundary_entities, dim - 1);
  for (const auto& [d, tag] : boundary_entities) {
    std::vector<int> up, down;
    gmsh::model::getAdjacencies(d, tag, up, down);
    if (up.size() != 1) continue;
    const auto owner = body.find(up[0]);
    if (owner == body.end()) continue;
    // The bounding box tells the raceway bore from the outside diameter (a full circle's centre is the axis) and
    // the end faces by their constant z.
    double x0 = 0.0, y0 = 0.0, z0 = 0.0, x1 = 0.0, y1 = 0.0, z1 = 0.0;
    gmsh::model::getBoundingBox(d, tag, x0, y0, z0, x1, y1, z1);
    const double reach = std::max({std::abs(x0), std::abs(x1), std::abs(y0), std::abs(y1)});
    int group = needle_surface;
    const double centre[2] = {0.5 * (x0 + x1), 0.5 * (y0 + y1)};
    if (!film_bodies && owner->second != needles && raceway_under(centre, owner->second == shaft) != 0)
      group = raceway_under(centre, owner->second == shaft); // the raceway under a film layer
    else if (owner->second == shaft)
      group = shaft_surface;
    else if (owner->second == outer_ring)
      group = reach < 0.5 * (ro + R) ? outer_raceway : outer_surface;
    else if (owner->second >= first_contact)
      group = contact_sides; // the films' short sides, in the oil
    else if (const int flat = !film_bodies && owner->second == needles ? contact_of(middle_of(d, tag).data()) : 0;
             flat != 0)
      group = flat; // a needle's flat, facing a raceway across the film layer
    surfaces[group].push_back(tag);
  }
  for (const auto& [group, tags] : surfaces) {
    gmsh::model::addPhysicalGroup(dim - 1, tags, group);
    gmsh::model::setPhysicalName(dim - 1, group,
                                 group >= first_contact + 2 * Z ? name_of_body(group - 2 * Z) + "_raceway"
                                 : group >= first_contact       ? name_of_body(group)
                                                                : needle_section_surface_names()[group - 1]);
  }
  // Film sizes (for the heat densities), from the geometry: the bodies' areas or the flats' lengths in the section,
  // times the needle length in 3D (volumes, areas).
  result.inner_contact_size.assign(Z, 0.0);
  result.outer_contact_size.assign(Z, 0.0);
  const auto add_size = [&](int entity_dim, int tag, int phys) {
    double mass = 0.0;
    occ::getMass(entity_dim, tag, mass);
    if (s.length_m > 0.0) mass *= s.length_m;
    const int k = phys - first_contact;
    (k < Z ? result.inner_contact_size[k] : result.outer_contact_size[k - Z]) += mass;
  };
  for (const auto& [tag, phys] : body)
    if (phys >= first_contact) add_size(dim, tag, phys);
  for (const auto& [group, tags] : surfaces)
    if (group >= first_contact && group < first_contact + 2 * Z)
      for (int tag : tags) add_size(dim - 1, tag, group);
  if (!film_bodies)
    for (int k = 0; k < 2 * Z; ++k)
      if (!((k < Z ? result.inner_contact_size[k] : result.outer_contact_size[k - Z]) > 0.0))
        throw ModelError("fem: the flat of contact " + std::to_string(k) + " was not found on the meshed section");
  result.nodes = mesh_model(dim, "fem.size");
  result.mesh = Mesh::from_gmsh_model(Geometry::planar);
  if (s.length_m > 0.0) {
    // The shaft and the ring longer than the needles (P0 Table 1: ring 6.9 mm, shaft 17.3 mm against 6.8 mm
    // needles): beyond the needles' ends by their overhang, in layers of about the needles' layer thickness. Their
    // sides there: the shaft's in air (shaft_ends), the ring's bore in oil, its outside as within.
    Extrusion e;
    e.length_m = s.length_m;
    e.layers = s.layers;
    e.size_key = "fem.layers"; // the section passed fem.size's check: the layers (and overhangs) make it too big
    const double ring_overhang = 0.5 * (std::max(s.ring_length_m, s.length_m) - s.length_m);
    const double shaft_overhang = 0.5 * (std::max(s.shaft_length_m, s.length_m) - s.length_m);
    if (ring_overhang > 0.0) e.overhang_m["outer_ring"] = ring_overhang;
    if (shaft_overhang > 0.0) e.overhang_m["shaft"] = shaft_overhang;
    const auto& names = needle_section_surface_names();
    e.end_faces = names[end_faces - 1];
    e.added_boundaries[e.end_faces] = end_faces;
    e.added_boundaries[names[outer_raceway - 1]] = outer_raceway;
    if (shaft_overhang > 0.0) e.added_boundaries[names[shaft_ends - 1]] = shaft_ends;
    e.beyond = [&names](const std::string& extended, const std::string& surface) {
      if (extended == "shaft") return names[shaft_ends - 1];
      return surface == names[outer_surface - 1] ? surface : names[outer_raceway - 1];
    };
    result.mesh = Mesh::extruded(result.mesh, e);
    result.nodes = result.mesh.vertices();
  }
  result.mesh_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

} // namespace

const std::vector<std::string>& needle_section_surface_names() {
  // In SurfaceTag order (tag - 1).
  static const std::vector<std::string> names = {"shaft_surface", "needle_surface", "outer_raceway", "outer_surface",
                                                 "end_faces",     "contact_sides",  "shaft_ends"};
  return names;
}

NeedleSection needle_bearing_section(const NeedleSectionSpec& spec) {
  NeedleSection section;
  try {
    const std::scoped_lock gmsh_lock(fem_library_lock());
    section = build_section(spec);
  } catch (const std::string& gmsh_error) { // Gmsh reports its errors as strings
    throw ModelError("fem: Gmsh failed building the needle-bearing section: " + gmsh_error);
  }
  return section;
}

} // namespace rbsim::fem
