#include "app/monitors.hpp"

#include <cmath>
#include <set>

namespace velarium::app {

namespace {
const char* kLoadComponents[6] = {"fx", "fy", "fz", "mx", "my", "mz"};
}

Monitors::Monitors(const io::Config& root, const lbm::FluidCase& fluid, bool withMembrane) {
  // Every named obstacle's force and moment get columns of their own,
  // OBSTACLE.fx .. OBSTACLE.mz, after the case's monitors.
  // An obstacle's own name is taken too: summary.json nests its columns
  // under it ("monitors": {"box": {"fx": ..}}).
  std::set<std::string> seen{"time"};
  for (const auto& o : fluid.obstacles) {
    seen.insert(o.name);
    for (const char* c : kLoadComponents) seen.insert(o.name + "." + c);
  }
  for (const io::Config& m : root.list("monitors")) {
    if (withMembrane && m.string("type") == "displacement") continue;
    const std::string& name = m.string("name");
    if (!seen.insert(name).second)
      m.fail("name", "is used twice (or is 'time', an obstacle's name or its column OBSTACLE.fx .. .mz): monitor "
                     "names are column names and must be unique");
    if (m.string("type") == "obstacle_force") {
      int index = -1;
      for (std::size_t k = 0; k < fluid.obstacles.size(); ++k)
        if (fluid.obstacles[k].name == m.string("obstacle")) index = int(k);
      if (index < 0) m.fail("obstacle", "names no entry of obstacles: (check the spelling)");
      names_.push_back(name);
      probes_.push_back({{0, 0, 0}, m.string("component"), index});
      continue;
    }
    if (m.string("type") != "probe") m.fail("type", "reads the membrane: a fluid run records probe and obstacle_force monitors");
    const auto at = m.vector3("at");
    for (int a = 0; a < 3; ++a)
      if (at[a] < fluid.min[a] || at[a] > fluid.max[a]) m.fail("at", "lies outside the domain (domain.min .. domain.max)");
    names_.push_back(name);
    probes_.push_back({at, m.string("quantity")});
  }
  for (std::size_t k = 0; k < fluid.obstacles.size(); ++k)
    for (const char* c : kLoadComponents) {
      names_.push_back(fluid.obstacles[k].name + "." + c);
      probes_.push_back({{0, 0, 0}, c, int(k)});
    }
}

std::vector<double> Monitors::sample(const lbm::FluidSolver& fluid) const {
  std::vector<double> v;
  std::vector<lbm::ObstacleLoadSI> loads;
  for (const Probe& p : probes_)
    if (p.obstacle >= 0) {
      loads = fluid.obstacleLoads();
      break;
    }
  for (const Probe& p : probes_) {
    if (p.obstacle >= 0) {
      const auto& l = loads[std::size_t(p.obstacle)];
      const int a = p.quantity[1] - 'x';
      v.push_back(p.quantity[0] == 'f' ? l.force[a] : l.moment[a]);
      continue;
    }
    const auto s = fluid.probe(p.at);
    if (p.quantity == "ux") v.push_back(s[0]);
    else if (p.quantity == "uy") v.push_back(s[1]);
    else if (p.quantity == "uz") v.push_back(s[2]);
    else if (p.quantity == "speed") v.push_back(std::sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]));
    else v.push_back(s[3]);
  }
  return v;
}

}  // namespace velarium::app
