// The drawn form of one flaw (docs/model.md §8): its centre curve, and the closed polygon of the
// region it removes when it has a width.
#pragma once

#include <string>

#include "geometry/geometry.hpp"

namespace pdp::geometry {

struct FlawShape {
  std::vector<Point2> curve;   // open polyline: the cut
  std::vector<Point2> region;  // closed polygon (last vertex not repeated); empty if width == 0
};

// Segments per sinusoid curve. With L = 30 mm the chord sagitta L pi^2 / (16 n^2) is below
// 1e-6 m, far below any dx used; a multiple of 4 puts vertices at x' = 0, +-L/4, +-L/2.
inline constexpr int kSinusoidSegments = 512;

// Builds the shape of a flaw whose numbers are already checked (length > 0, width >= 0,
// polyline with >= 2 distinct consecutive points). Throws CaseError(key_prefix + ".points")
// for a polyline that bends too sharply for its width.
FlawShape make_flaw_shape(const FlawSpec& spec, const std::string& key_prefix);

}  // namespace pdp::geometry
