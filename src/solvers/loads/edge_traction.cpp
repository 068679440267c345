#include "solvers/loads/edge_traction.hpp"

namespace pdp {

EdgeTraction::EdgeTraction(const Body& body, const LoadingSpec& loading)
    : Load(body, load_sense(loading)), sigma_x_(loading.sigma_x), sigma_y_(loading.sigma_y) {
  for (std::int64_t i = 0; i < body.n(); ++i) {
    if (body.region[i] != kSpecimen) continue;
    if (body.edge_ny[i] > 0) top_.push_back(i);
    if (body.edge_ny[i] < 0) bottom_.push_back(i);
  }
}

void EdgeTraction::apply(Fields& f, double level, double) const {
  const double dx = body_.lattice.dx, sx = level * sigma_x_, sy = level * sigma_y_;
  for (std::int64_t i = 0; i < body_.n(); ++i) {
    f.bx[i] = sx / dx * body_.edge_nx[i];
    f.by[i] = sy / dx * body_.edge_ny[i];
  }
}

double EdgeTraction::stress(const Fields& f) const {
  double force = 0;
  for (auto i : top_) force += body_.volume[i] * f.by[i];
  return 0.0 - force / (width() * body_.thickness);  // 0 - : no "-0" when unloaded
}

double EdgeTraction::strain(const Fields& f, double) const {
  auto mean_uy = [&](const std::vector<std::int64_t>& idx) {
    double s = 0;
    for (auto i : idx) s += f.uy[i];
    return idx.empty() ? 0.0 : s / double(idx.size());
  };
  return -(mean_uy(top_) - mean_uy(bottom_)) / height();
}

}  // namespace pdp
