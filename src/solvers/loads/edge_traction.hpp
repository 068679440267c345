// Traction loading (docs/model.md §7): b = level sigma n / dx on the points of the outline's
// edge band, n the outward normal Body gives them. One class serves both topologies: on the
// uniform grid n is +-1 per side of an edge cell, on a gmsh outline (mesh grid) the normal
// of the nearest outline segments; the band one dx wide carries the traction's resultant.
#pragma once

#include "solvers/loads/load.hpp"

namespace pdp {

class EdgeTraction final : public Load {
 public:
  EdgeTraction(const Body& body, const LoadingSpec& loading);
  void apply(Fields& f, double level, double level_rate) const override;
  // The resultant of the y body forces on the upper edge band (the points whose normal points
  // up) over the outline's bounding-box width times the thickness: the applied sigma_y as
  // the discretised load carries it (level sigma_y for a rectangle, within the band's
  // discretisation for a curved outline), compression positive.
  double stress(const Fields& f) const override;
  // Mean uy of the lower edge band minus that of the upper one, over the outline's height.
  double strain(const Fields& f, double level) const override;

 private:
  double sigma_x_, sigma_y_;
  std::vector<std::int64_t> top_, bottom_;  // edge-band points with normals up / down
};

}  // namespace pdp
