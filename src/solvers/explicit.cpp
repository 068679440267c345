#include <chrono>
#include <cmath>
#include <limits>

#include "core/comm.hpp"
#include "solvers/integrator.hpp"

namespace pdp {

ExplicitIntegrator::ExplicitIntegrator(const Body& body, const Load& load, double density,
                                       double dt)
    : body_(body), load_(load), inv_rho_(1.0 / density), dt_(dt) {}

double ExplicitIntegrator::stable_dt(const Body& body, double density) {
  double worst = 0;
  for (std::int64_t i = body.interior_begin(); i < body.interior_end(); ++i) {
    if (!body.present(i)) continue;
    double sum = 0;
    body.for_each_bond(i, [&](std::int64_t, std::int64_t, double, double, double len, double,
                              double coef) { sum += body.c * coef / len; });
    worst = std::max(worst, sum);
  }
  worst = -comm::min(body.strip, -worst);  // over the strips: exact in any order
  return worst > 0 ? std::sqrt(2.0 * density / worst) : std::numeric_limits<double>::infinity();
}

void ExplicitIntegrator::start(Fields& f, ForceModel& forces) { evaluate(f, forces); }

void ExplicitIntegrator::half_kick(Fields& f) const {
  const double h = 0.5 * dt_ * inv_rho_;
  const auto& mx = load_.free_x();
  const auto& my = load_.free_y();
  const std::int64_t n = body_.n();
#pragma omp parallel for simd schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    f.vx[i] += mx[i] * h * (f.fx[i] + f.bx[i]);  // Eq. 34
    f.vy[i] += my[i] * h * (f.fy[i] + f.by[i]);
  }
}

void ExplicitIntegrator::drift(Fields& f) const {
  const auto& mx = load_.free_x();
  const auto& my = load_.free_y();
  const std::int64_t n = body_.n();
#pragma omp parallel for simd schedule(static)
  for (std::int64_t i = 0; i < n; ++i) {
    f.ux[i] += mx[i] * dt_ * f.vx[i];  // Eq. 35
    f.uy[i] += my[i] * dt_ * f.vy[i];
  }
}

IterationStats ExplicitIntegrator::evaluate(Fields& f, ForceModel& forces) const {
  IterationStats st;
  const auto t0 = std::chrono::steady_clock::now();
  st.broken = forces.compute(f);
  st.force_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return st;
}

}  // namespace pdp
