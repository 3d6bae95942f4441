#include "lbm/options/obstacle_schema.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace velarium::lbm {

void declareObstacleSchema(io::Schema& schema) {
  auto& o = schema.sectionList("obstacles",
                               "Rigid obstacles: cells whose centre lies inside are solid; walls are interpolated "
                               "bounce-back (Bouzidi et al. 2001) from the signed distance; force and moment by "
                               "momentum exchange (monitor type obstacle_force)");
  o.string("name", "unique name; its force (N) and moment (N m, about moment_about) are the columns NAME.fx, .fy, .fz, .mx, .my, .mz of timeseries.csv (and obstacle_force monitors may pick one)").required();
  o.choice("wall", {"interpolated", "central", "multireflection", "halfway"},
           "interpolated: Bouzidi linear bounce-back at the true surface; central: the central linear "
           "interpolation of Ginzburg & d'Humieres 2003 at the true surface (its wall does not move with the "
           "viscosity under TRT; for steady or moderate-Re flows, tau >= 0.55); multireflection: the MR1 rule of "
           "Ginzburg & d'Humieres 2003 with its post-collision correction, exact for parabolic profiles at any wall "
           "fraction (the most accurate loads, e.g. lift; BGK or TRT without LES only, and best at tau >= 0.6; a link "
           "whose two cells behind the wall lie on another MPI rank takes the central rule, so results then depend "
           "slightly on the rank count); halfway: staircase of cell faces")
      .defaultValue("interpolated");
  o.vector3("moment_about", "m", "point the moment is taken about (default: centre of the obstacle's bounding box)");
  auto& box = o.variant("box", "an axis-aligned box");
  box.vector3("min", "m", "lower corner").required();
  box.vector3("max", "m", "upper corner").required();
  auto& sphere = o.variant("sphere", "a sphere");
  sphere.vector3("center", "m", "centre").required();
  sphere.real("radius", "m", "radius").required().greaterThan(0);
  auto& cyl = o.variant("cylinder", "a circular cylinder along a coordinate axis");
  cyl.vector3("center", "m", "centre (of the axis segment)").required();
  cyl.real("radius", "m", "radius").required().greaterThan(0);
  cyl.choice("axis", {"x", "y", "z"}, "axis direction").defaultValue("z");
  cyl.real("length", "m", "length along the axis (absent: through the whole domain)").greaterThan(0);
  auto& mesh = o.variant("mesh", "a closed triangle surface from an STL (ASCII or binary) or OBJ file, voxelized "
                                 "with OpenVDB (mesh to level set)");
  mesh.file("file", "the .stl or .obj file (relative to the case file)").required();
  mesh.real("scale", "-", "factor from file units to m").defaultValue(1.0).greaterThan(0);
  mesh.vector3("offset", "m", "translation added after scaling").defaultValue(std::array<double, 3>{0, 0, 0});
}

std::vector<Obstacle> readObstacles(const io::Config& root, const std::array<double, 3>& domainMin,
                                    const std::array<double, 3>& domainMax) {
  std::vector<Obstacle> out;
  std::set<std::string> names;
  for (const io::Config& c : root.list("obstacles")) {
    Obstacle o;
    o.name = c.string("name");
    if (!names.insert(o.name).second) c.fail("name", "is used by another obstacle: names must be unique");
    o.interpolated = c.string("wall") != "halfway";
    o.central = c.string("wall") == "central";
    o.multireflection = c.string("wall") == "multireflection";
    const std::string& type = c.string("type");
    std::string placeKey;
    if (type == "box") {
      o.kind = ObstacleKind::Box;
      o.lower = c.vector3("min");
      o.upper = c.vector3("max");
      for (int a = 0; a < 3; ++a)
        if (!(o.upper[a] > o.lower[a])) c.fail("max", "must exceed min on every axis");
      placeKey = "min";
    } else if (type == "sphere" || type == "cylinder") {
      o.kind = type == "sphere" ? ObstacleKind::Sphere : ObstacleKind::Cylinder;
      o.center = c.vector3("center");
      o.radius = c.real("radius");
      if (type == "cylinder") {
        o.axis = c.string("axis")[0] - 'x';
        if (c.has("length")) o.length = c.real("length");
      }
      placeKey = "center";
    } else {
      o.kind = ObstacleKind::Mesh;
      TriangleMesh m;
      try {
        m = readTriangleMesh(c.path("file"));
      } catch (const std::exception& e) {
        c.fail("file", e.what());
      }
      if (auto problem = openEdgesProblem(m)) c.fail("file", *problem);
      const double s = c.real("scale");
      const auto off = c.vector3("offset");
      for (auto& p : m.points)
        for (int a = 0; a < 3; ++a) p[a] = s * p[a] + off[a];
      o.mesh = std::make_shared<TriangleMesh>(std::move(m));
      placeKey = "offset";
    }
    const auto lo = o.boundsLower(), hi = o.boundsUpper();
    bool overlaps = true;
    for (int a = 0; a < 3; ++a) overlaps &= hi[a] > domainMin[a] && lo[a] < domainMax[a];
    if (!overlaps)
      c.fail(placeKey, "puts obstacle '" + o.name + "' entirely outside the domain (domain.min .. domain.max): "
                           "move it inside or remove it");
    if (c.has("moment_about")) o.momentAbout = c.vector3("moment_about");
    else
      for (int a = 0; a < 3; ++a)
        o.momentAbout[a] = o.kind == ObstacleKind::Cylinder && a == o.axis && o.length <= 0
                               ? o.center[a]
                               : 0.5 * (std::max(lo[a], domainMin[a]) + std::min(hi[a], domainMax[a]));
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace velarium::lbm
