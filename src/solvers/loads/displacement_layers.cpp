#include "solvers/loads/displacement_layers.hpp"

namespace pdp {

DisplacementLayers::DisplacementLayers(const Body& body, const LoadingSpec& loading)
    : Load(body, load_sense(loading)), lateral_fixed_(loading.lateral == Lateral::Fixed) {
  for (std::int64_t i = 0; i < body.n(); ++i) {
    const bool top = body.region[i] == kTopLayer, bottom = body.region[i] == kBottomLayer;
    if (top) top_.push_back(i);
    if (bottom) bottom_.push_back(i);
    if (top || bottom) free_x_[i] = lateral_fixed_ ? 0.0 : 1.0;
  }
}

void DisplacementLayers::apply(Fields& f, double level, double level_rate) const {
  for (auto i : top_) {
    f.uy[i] = level;
    f.vy[i] = level_rate;
    if (lateral_fixed_) f.ux[i] = f.vx[i] = 0.0;
  }
  for (auto i : bottom_) {
    f.uy[i] = -level;
    f.vy[i] = -level_rate;
    if (lateral_fixed_) f.ux[i] = f.vx[i] = 0.0;
  }
}

double DisplacementLayers::stress(const Fields& f) const {
  double force = 0;
  for (auto i : top_) force += body_.volume[i] * f.fy[i];
  return force / (width() * body_.thickness);
}

double DisplacementLayers::strain(const Fields&, double level) const {
  return -(2.0 * level) / height();
}

}  // namespace pdp
