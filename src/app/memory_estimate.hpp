// The memory a run will take, computed from the case before anything large is allocated, so
// that a grid too fine for the machine is refused at once with the key to change instead of
// dying in std::bad_alloc (or in gmsh) minutes later.
#pragma once

#include <cstdint>
#include <optional>

#include "model/build_body.hpp"

namespace pdp::app {

struct MemoryEstimate {
  std::int64_t points = 0;  // stored points: lattice cells incl. padding, or mesh elements
  std::int64_t bonds = 0;   // stored bonds: stencil entries x cells, or mesh families
  double bytes_per_point = 0, bytes_per_bond = 0;
  double meshing_bytes = 0;  // gmsh's (mesh grids only)
  std::int64_t bytes = 0;    // peak: everything above plus the program itself
};
MemoryEstimate estimate_memory(const Case& kase, const CaseGeometry& geometry);

// MemAvailable of /proc/meminfo in bytes, when the system reports it.
std::optional<std::int64_t> available_memory();

// Throws a CaseError on grid.dx when `e` exceeds `available` bytes.
void check_memory(const MemoryEstimate& e, std::int64_t available);

}  // namespace pdp::app
