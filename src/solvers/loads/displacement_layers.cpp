#include "solvers/loads/displacement_layers.hpp"

#include "core/comm.hpp"

namespace pdp {

DisplacementLayers::DisplacementLayers(const Body& body, const LoadingSpec& loading)
    : Load(body, load_sense(loading)), lateral_fixed_(loading.lateral == Lateral::Fixed) {
  // The interior's: a strip's halo points are its neighbour's (their values arrive with the halo).
  for (std::int64_t i = body.interior_begin(); i < body.interior_end(); ++i) {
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
  std::vector<double> terms;  // added in point order over the strips (core/comm.hpp)
  terms.reserve(top_.size());
  for (auto i : top_) terms.push_back(body_.volume[i] * f.fy[i]);
  double force = 0;
  comm::ordered_sums(body_.strip, terms, 1, &force);
  return force / (width() * body_.thickness);
}

double DisplacementLayers::strain(const Fields&, double level) const {
  return -(2.0 * level) / height();
}

}  // namespace pdp
