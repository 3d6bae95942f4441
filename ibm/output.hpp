#pragma once
// What the immersed boundary hands to the surface writer
// (io/hdf5/surface_writer.hpp), in SI: markers as 1-point cells with their
// fields, and per-element means for the membrane mesh. The record owns its
// arrays; io::SurfaceMesh takes spans of them:
//
//   auto rec = ibm::markerRecord(markers, pressure, scale);
//   io::SurfaceMesh mesh{rec.points, rec.cells, 1};   // rank 0 only: replicated data
//   auto frame = writer.frame(step, time, mesh);
//   for (const auto& f : rec.fields) frame.pointData<double>(f.name, f.data, f.components);
//   // per element: frame.cellData<double>(f.name, f.data, f.components) for elementRecord().fields
#include "ibm/markers.hpp"
#include "ibm/pressure.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace velarium::ibm {

// Lattice -> SI: x_SI = origin + dx * x; p_SI = pressure * p; force per area
// (the membrane load) = pressure * (force density * dx) since a lattice force
// density times one cell is a traction.
struct OutputScale {
  std::array<double, 3> origin{0, 0, 0};
  double dx = 1;        // m per cell
  double pressure = 1;  // Pa per lattice pressure unit (rho_SI c^2 with c = dx/dt)
};

struct SurfaceField {
  std::string name;
  int components = 1;
  std::vector<double> data;
};

struct MarkerRecord {
  std::vector<double> points;       // x y z per marker, m
  std::vector<std::int64_t> cells;  // 0 .. N-1 (one point per cell)
  // normal, area (m^2), traction (load on the structure, Pa), p_plus, p_minus,
  // dp (Pa), cp_plus, cp_minus, dcp
  std::vector<SurfaceField> fields;
};

MarkerRecord markerRecord(const Markers& markers, const TwoSidedPressure& pressure, const OutputScale& scale);

// Area-weighted means per element of dp, cp_plus, cp_minus, dcp (Pa / -).
std::vector<SurfaceField> elementFields(const Markers& markers, const TwoSidedPressure& pressure, int elements,
                                        const OutputScale& scale);

}  // namespace velarium::ibm
