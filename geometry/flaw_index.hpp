// The flaws of a case prepared for the two questions asked once per point and once per bond:
// is a point removed, is a bond cut. A uniform grid of buckets over the flaws' bounding box
// lists the flaw segments near each cell, so a bond far from every flaw is rejected by one
// bounding-box test and a bond near one is tested exactly (CGAL do_intersect) against a few
// segments only.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "geometry/cgal_kernel.hpp"
#include "geometry/flaw_shapes.hpp"

namespace pdp::geometry {

struct FlawIndex {
  explicit FlawIndex(std::vector<FlawShape> shapes);

  bool removes(double x, double y) const;
  bool cuts(double ax, double ay, double bx, double by) const;
  // The box of every segment (xmin, xmax, ymin, ymax); empty (xmin > xmax) without segments.
  const std::array<double, 4>& bbox() const { return bbox_; }

  std::vector<FlawShape> shapes;

 private:
  struct Region {
    std::vector<KPoint> polygon;
    std::array<double, 4> bbox;  // xmin, xmax, ymin, ymax
  };
  std::vector<Region> regions_;
  // Every centre-curve and face segment, with its bounding box for a cheap reject.
  std::vector<KSegment> segments_;
  std::vector<std::array<double, 4>> seg_bbox_;
  // Bucket grid: cell (i, j) holds cell_segs_[cell_start_[j*nx+i] .. cell_start_[j*nx+i+1]).
  std::array<double, 4> bbox_;
  double cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::int32_t> cell_start_, cell_segs_;
};

}  // namespace pdp::geometry
