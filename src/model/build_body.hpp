#pragma once

#include "core/body.hpp"
#include "geometry/geometry.hpp"

namespace pdp {

// The padded lattice of the uniform grid over `specimen` (padding `reach` cells on every side,
// boundary layers above and below under displacement loading), without allocating anything.
Lattice uniform_lattice(const Case& kase, const geometry::Specimen& specimen, int reach);
int boundary_layers(const Case& kase);  // rows of each boundary layer (0 under tractions)

// grid.kind "uniform": lays the uniform grid over the specimen (cell centres inside the
// outline and outside every finite-width flaw) and adds the boundary layers of displacement
// loading. grid.kind "mesh": gmsh's element centroids and areas (geometry::mesh_points), bonds
// as a CSR list. Both: builds the bonds with partial volumes, cuts those crossing a flaw, and
// applies the surface correction if asked.
Body build_body(const Case& kase, const geometry::Specimen& specimen, const geometry::Flaws& flaws);

}  // namespace pdp

namespace pdp {
// The geometry of a case: its outline (relative paths resolved from the case file's folder)
// and its flaws, validated.
struct CaseGeometry {
  geometry::Specimen specimen;
  geometry::Flaws flaws;
};
CaseGeometry case_geometry(const Case& kase);
}  // namespace pdp
