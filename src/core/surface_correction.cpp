#include "core/surface_correction.hpp"

#include <cmath>

namespace pdp {

namespace {
constexpr double kCalibrationStrain = 1e-3;  // docs/model.md §5
}

std::vector<double> uniaxial_pd_energy(const Body& body, int axis, double eps) {
  const std::int64_t n = body.n();
  std::vector<double> w(n, 0.0);
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!body.present(i)) continue;
    double sum = 0;
    body.for_each_bond(i, [&](std::int64_t b, std::int64_t, double xix, double xiy, double len,
                              double) {
      // Under a uniform strain the stretch depends on the bond vector only (exact, not linearised).
      const double ex = xix * (axis == 0 ? 1.0 + eps : 1.0);
      const double ey = xiy * (axis == 1 ? 1.0 + eps : 1.0);
      const double s = std::sqrt(ex * ex + ey * ey) / len - 1.0;
      // W = 1/2 sum omega V beta, omega = c s^2 |xi| / 2
      sum += 0.5 * (0.5 * body.c * s * s * len) * body.coef[b];
    });
    w[i] = sum;
  }
  return w;
}

SurfaceFactors surface_factors(const Body& body, double E, double nu) {
  const double eps = kCalibrationStrain;
  const double w_classical = E * eps * eps / (2.0 * (1.0 - nu * nu));
  SurfaceFactors g;
  const auto wx = uniaxial_pd_energy(body, 0, eps);
  const auto wy = uniaxial_pd_energy(body, 1, eps);
  g.gx.assign(body.n(), 1.0);
  g.gy.assign(body.n(), 1.0);
  for (std::int64_t i = 0; i < body.n(); ++i) {
    if (!body.present(i) || wx[i] <= 0 || wy[i] <= 0) continue;  // isolated point: no bonds
    g.gx[i] = w_classical / wx[i];
    g.gy[i] = w_classical / wy[i];
  }
  return g;
}

void apply_surface_correction(Body& body, const SurfaceFactors& g) {
  const std::int64_t n = body.n();
  // Each directed bond takes the mean of its two points' factors, so a bond and its reverse
  // get the same correction.
#pragma omp parallel for schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    if (!body.present(i)) continue;
    body.for_each_bond(i, [&](std::int64_t b, std::int64_t j, double xix, double xiy,
                              double len, double) {
      if (body.coef[b] == 0.0) return;
      const double Gx = 0.5 * (g.gx[i] + g.gx[j]);
      const double Gy = 0.5 * (g.gy[i] + g.gy[j]);
      const double a = xix / len / Gx, c = xiy / len / Gy;
      body.coef[b] /= std::sqrt(a * a + c * c);
    });
  }
}

}  // namespace pdp
