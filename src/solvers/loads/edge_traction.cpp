#include "solvers/loads/edge_traction.hpp"

#include "core/comm.hpp"

namespace pdp {

EdgeTraction::EdgeTraction(const Body& body, const LoadingSpec& loading)
    : Load(body, load_sense(loading)), sigma_x_(loading.sigma_x), sigma_y_(loading.sigma_y) {
  // The interior's: a strip's halo points are its neighbour's.
  for (std::int64_t i = body.interior_begin(); i < body.interior_end(); ++i) {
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
  std::vector<double> terms;  // added in point order over the strips (core/comm.hpp)
  terms.reserve(top_.size());
  for (auto i : top_) terms.push_back(body_.volume[i] * f.by[i]);
  double force = 0;
  comm::ordered_sums(body_.strip, terms, 1, &force);
  return 0.0 - force / (width() * body_.thickness);  // 0 - : no "-0" when unloaded
}

double EdgeTraction::strain(const Fields& f, double) const {
  auto mean_uy = [&](const std::vector<std::int64_t>& idx) {
    std::vector<double> terms;  // added in point order over the strips (core/comm.hpp)
    terms.reserve(idx.size());
    for (auto i : idx) terms.push_back(f.uy[i]);
    double s = 0;
    comm::ordered_sums(body_.strip, terms, 1, &s);
    const std::int64_t count = comm::sum(body_.strip, std::int64_t(idx.size()));
    return count == 0 ? 0.0 : s / double(count);
  };
  return -(mean_uy(top_) - mean_uy(bottom_)) / height();
}

}  // namespace pdp
