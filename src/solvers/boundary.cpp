#include "solvers/boundary.hpp"

namespace pdp {

Boundary::Boundary(const Body& body, const Case& kase) : body_(body) {
  const std::int64_t n = body.n();
  free_x_.assign(n, 0.0);
  free_y_.assign(n, 0.0);
  lateral_fixed_ = kase.loading.lateral == Lateral::Fixed;
  width_ = kase.specimen.width;
  height_ = kase.specimen.height;
  thickness_ = kase.specimen.thickness;
  for (std::int64_t i = 0; i < n; ++i) {
    switch (body.region[i]) {
      case kSpecimen:
        free_x_[i] = free_y_[i] = 1.0;
        if (body.edge_ny[i] > 0) top_row_.push_back(i);
        if (body.edge_ny[i] < 0) bottom_row_.push_back(i);
        break;
      case kTopLayer:
        top_.push_back(i);
        free_x_[i] = lateral_fixed_ ? 0.0 : 1.0;
        break;
      case kBottomLayer:
        bottom_.push_back(i);
        free_x_[i] = lateral_fixed_ ? 0.0 : 1.0;
        break;
      default:
        break;
    }
  }
}

void Boundary::prescribe(Fields& f, double opening, double rate) const {
  for (auto i : top_) {
    f.uy[i] = 0.5 * opening;
    f.vy[i] = 0.5 * rate;
    if (lateral_fixed_) f.ux[i] = f.vx[i] = 0.0;
  }
  for (auto i : bottom_) {
    f.uy[i] = -0.5 * opening;
    f.vy[i] = -0.5 * rate;
    if (lateral_fixed_) f.ux[i] = f.vx[i] = 0.0;
  }
}

void Boundary::set_traction(Fields& f, double sigma_x, double sigma_y) const {
  const double dx = body_.lattice.dx;
  for (std::int64_t i = 0; i < body_.n(); ++i) {
    f.bx[i] = sigma_x / dx * body_.edge_nx[i];
    f.by[i] = sigma_y / dx * body_.edge_ny[i];
  }
}

double Boundary::axial_stress(const Fields& f) const {
  double force = 0;
  for (auto i : top_) force += body_.volume[i] * f.fy[i];
  return force / (width_ * thickness_);
}

double Boundary::axial_strain(const Fields& f, double opening) const {
  if (has_layers()) return -opening / height_;
  auto mean_uy = [&](const std::vector<std::int64_t>& idx) {
    double s = 0;
    for (auto i : idx) s += f.uy[i];
    return idx.empty() ? 0.0 : s / double(idx.size());
  };
  return -(mean_uy(top_row_) - mean_uy(bottom_row_)) / height_;
}

}  // namespace pdp
