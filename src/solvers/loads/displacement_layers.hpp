// Displacement loading of the uniform grid (docs/model.md §7): the virtual boundary layers
// above and below the specimen move by +-level along y; their x displacement is integrated
// (free) or held at 0 (fixed, rough platens).
#pragma once

#include "solvers/loads/load.hpp"

namespace pdp {

class DisplacementLayers final : public Load {
 public:
  DisplacementLayers(const Body& body, const LoadingSpec& loading);
  // The top layer to uy = level, the bottom one to -level (level < 0 closes the gap).
  void apply(Fields& f, double level, double level_rate) const override;
  // The force the specimen's bonds exert on the top layer (layer-layer bonds cancel in the
  // sum) over the layer's width (the outline's bounding-box width, which the layer spans)
  // times the thickness.
  double stress(const Fields& f) const override;
  // The imposed gap change 2 level over the outline's bounding-box height.
  double strain(const Fields& f, double level) const override;

 private:
  std::vector<std::int64_t> top_, bottom_;  // layer points
  bool lateral_fixed_;
};

}  // namespace pdp
