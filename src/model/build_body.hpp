#pragma once

#include <optional>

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

// Rank `rank`'s strip of the uniform-grid body split over `ranks` (core/strip.hpp), built from a
// window of its rows alone, so that a rank's setup memory is its strip's, not the whole body's:
// bitwise cut_strip(build_body(...), rank, ranks), except `prebroken`, which counts the flaw cuts
// of the strip's own rows (their sum over the ranks is the whole body's). std::nullopt where a
// window cannot give the whole body's values (a perturbation, which draws over the whole body;
// a window without a whole family): build the whole body and cut it then.
std::optional<Body> build_strip(const Case& kase, const geometry::Specimen& specimen,
                                const geometry::Flaws& flaws, int rank, int ranks);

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
