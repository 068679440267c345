#include "solvers/loads/load.hpp"

#include "solvers/loads/displacement_layers.hpp"
#include "solvers/loads/edge_traction.hpp"

namespace pdp {

Sense load_sense(const LoadingSpec& l) {
  double s = l.end != 0 ? l.end : l.rate;  // end: the quasi-static solver's target
  if (l.kind == LoadingKind::Traction) s = l.sigma_y != 0 ? l.sigma_y : l.sigma_x;
  return s > 0 ? Sense::Tension : Sense::Compression;
}

Load::Load(const Body& body, Sense sense)
    : body_(body), free_x_(body.n(), 0.0), free_y_(body.n(), 0.0), sense_(sense) {
  for (std::int64_t i = 0; i < body.n(); ++i)
    if (body.region[i] == kSpecimen) free_x_[i] = free_y_[i] = 1.0;
}

std::unique_ptr<Load> make_load(const Body& body, const LoadingSpec& loading) {
  switch (loading.kind) {
    case LoadingKind::Displacement:
      return std::make_unique<DisplacementLayers>(body, loading);
    case LoadingKind::Traction:
      break;
  }
  return std::make_unique<EdgeTraction>(body, loading);
}

}  // namespace pdp
