// The one CGAL kernel of the geometry layer: exact predicates (orientation, side-of tests are
// exact), inexact constructions (we construct nothing we then test again).
#pragma once

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <vector>

#include "geometry/geometry.hpp"

namespace pdp::geometry {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using KPoint = Kernel::Point_2;
using KSegment = Kernel::Segment_2;
// The traits argument of CGAL's polygon functions (is_simple_2, orientation_2): a named constant,
// because g++ 12 takes the empty traits member of a Polygon_2 for uninitialized when it is
// passed on by reference (a false -Wmaybe-uninitialized, fatal under PDP_WERROR).
inline constexpr Kernel kTraits{};

inline std::vector<KPoint> to_cgal(const std::vector<Point2>& pts) {
  std::vector<KPoint> out;
  out.reserve(pts.size());
  for (const auto& p : pts) out.emplace_back(p[0], p[1]);
  return out;
}

}  // namespace pdp::geometry
