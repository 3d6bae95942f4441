#include "membrane/formfinding/form_file.hpp"

#include "io/hdf5/h5_file.hpp"

#include <cstdint>
#include <sstream>
#include <stdexcept>

namespace velarium::membrane {
namespace {

constexpr const char* formatName = "velarium.formfinding";
constexpr std::int64_t formatVersion = 1;

using Sets = std::map<std::string, std::vector<int>>;

template <size_t N>
std::vector<std::int64_t> flatten(const std::vector<std::array<int, N>>& elements) {
  std::vector<std::int64_t> out;
  out.reserve(elements.size() * N);
  for (const auto& e : elements) out.insert(out.end(), e.begin(), e.end());
  return out;
}

template <size_t N>
std::vector<std::array<int, N>> unflatten(const std::vector<std::int64_t>& flat) {
  std::vector<std::array<int, N>> out(flat.size() / N);
  for (size_t k = 0; k < flat.size(); ++k) out[k / N][k % N] = static_cast<int>(flat[k]);
  return out;
}

std::vector<double> stressRows(const std::vector<ElementStress>& stress) {
  std::vector<double> out;
  for (const auto& s : stress) out.insert(out.end(), {s.t1.x(), s.t1.y(), s.t1.z(), s.n11, s.n22, s.n12});
  return out;
}

std::vector<ElementStress> stressFrom(const std::vector<double>& rows) {
  std::vector<ElementStress> out(rows.size() / 6);
  for (size_t k = 0; k < out.size(); ++k) {
    const double* r = &rows[6 * k];
    out[k] = {Eigen::Vector3d(r[0], r[1], r[2]), r[3], r[4], r[5]};
  }
  return out;
}

// Rank 0 holds the replicated data; the others contribute no rows. An
// empty array is not written (H5File refuses zero-row datasets) and reads
// back as empty.
template <class T>
void writeRoot(io::H5File& f, const std::string& name, const std::vector<T>& values, std::uint64_t row) {
  if (values.empty()) return;  // the same on every rank: the mesh is replicated
  int rank = 0;
  MPI_Comm_rank(f.comm(), &rank);
  const std::span<const T> mine = rank == 0 ? std::span<const T>(values) : std::span<const T>();
  f.write<T>(name, mine, row == 1 ? std::vector<std::uint64_t>{} : std::vector<std::uint64_t>{row});
}

void writeSets(io::H5File& f, const std::string& kind, const Sets& sets) {
  const std::string group = "/sets/" + kind;
  f.createGroup(group);
  std::string names;
  for (const auto& [name, members] : sets) {
    if (name.empty() || name.find('/') != std::string::npos || name.find('\n') != std::string::npos)
      throw std::invalid_argument(f.path().string() + ": set name '" + name +
                                  "' cannot be stored (empty, or contains '/' or a newline)");
    writeRoot(f, group + "/" + name, std::vector<std::int64_t>(members.begin(), members.end()), 1);
    names += name + "\n";
  }
  f.setAttribute(group, "names", names);
}

template <class T>
std::vector<T> readOptional(const io::H5File& f, const std::string& name) {
  return f.exists(name) ? f.readAll<T>(name) : std::vector<T>{};
}

Sets readSets(const io::H5File& f, const std::string& kind) {
  Sets sets;
  const std::string group = "/sets/" + kind;
  std::istringstream names(f.stringAttribute(group, "names"));
  for (std::string name; std::getline(names, name);) {
    const auto values = readOptional<std::int64_t>(f, group + "/" + name);
    sets[name].assign(values.begin(), values.end());
  }
  return sets;
}

}  // namespace

void saveFormFound(const FormFindingResult& r, const std::filesystem::path& file, MPI_Comm comm) {
  io::H5File f = io::H5File::create(file, comm);
  const Mesh& m = r.mesh;
  std::vector<double> nodes;
  nodes.reserve(3 * m.nodes.size());
  for (const auto& x : m.nodes) nodes.insert(nodes.end(), {x.x(), x.y(), x.z()});
  writeRoot(f, "/nodes", nodes, 3);
  writeRoot(f, "/triangles", flatten(m.triangles), 3);
  writeRoot(f, "/quads", flatten(m.quads), 4);
  writeRoot(f, "/lines", flatten(m.lines), 2);
  writeRoot(f, "/triangle_stress", stressRows(r.triangleStress), 6);
  writeRoot(f, "/quad_stress", stressRows(r.quadStress), 6);
  writeRoot(f, "/line_force", r.lineForce, 1);
  f.createGroup("/sets");
  writeSets(f, "node", m.nodeSets);
  writeSets(f, "triangle", m.triangleSets);
  writeSets(f, "quad", m.quadSets);
  writeSets(f, "line", m.lineSets);
  f.setAttribute("/", "format", std::string(formatName));
  f.setAttribute("/", "version", formatVersion);
  f.setAttribute("/", "iterations", static_cast<std::int64_t>(r.iterations));
  f.setAttribute("/", "converged", static_cast<std::int64_t>(r.converged ? 1 : 0));
  f.setAttribute("/", "residual", r.residual);
  f.close();
}

FormFindingResult loadFormFound(const std::filesystem::path& file, MPI_Comm comm) {
  const io::H5File f = io::H5File::open(file, comm);
  std::string format;
  try {
    format = f.stringAttribute("/", "format");
  } catch (const std::runtime_error&) {
  }
  if (format != formatName)
    throw std::runtime_error(file.string() + ": not a velarium form-finding file (no format attribute '" +
                             std::string(formatName) + "'); write it with saveFormFound");
  if (f.integerAttribute("/", "version") != formatVersion)
    throw std::runtime_error(file.string() + ": form-finding file version " +
                             std::to_string(f.integerAttribute("/", "version")) + ", this velarium reads version " +
                             std::to_string(formatVersion));
  FormFindingResult r;
  const auto nodes = readOptional<double>(f, "/nodes");
  for (size_t k = 0; k + 2 < nodes.size(); k += 3) r.mesh.nodes.emplace_back(nodes[k], nodes[k + 1], nodes[k + 2]);
  r.mesh.triangles = unflatten<3>(readOptional<std::int64_t>(f, "/triangles"));
  r.mesh.quads = unflatten<4>(readOptional<std::int64_t>(f, "/quads"));
  r.mesh.lines = unflatten<2>(readOptional<std::int64_t>(f, "/lines"));
  r.triangleStress = stressFrom(readOptional<double>(f, "/triangle_stress"));
  r.quadStress = stressFrom(readOptional<double>(f, "/quad_stress"));
  r.lineForce = readOptional<double>(f, "/line_force");
  r.mesh.nodeSets = readSets(f, "node");
  r.mesh.triangleSets = readSets(f, "triangle");
  r.mesh.quadSets = readSets(f, "quad");
  r.mesh.lineSets = readSets(f, "line");
  r.iterations = static_cast<int>(f.integerAttribute("/", "iterations"));
  r.converged = f.integerAttribute("/", "converged") != 0;
  r.residual = f.realAttribute("/", "residual");
  return r;
}

}  // namespace velarium::membrane
