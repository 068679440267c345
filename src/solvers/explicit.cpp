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
  const std::int64_t n = body.n();
  const auto family_sum = [&](std::int64_t i) {
    double sum = 0;
    body.for_each_bond(i, [&](std::int64_t, std::int64_t, double, double, double len, double,
                              double coef) { sum += body.c * coef / len; });
    return sum;
  };
  double worst = 0;
  // max is exact, so the result does not depend on the thread count.
  if (body.is_mesh()) {
#pragma omp parallel for schedule(static) reduction(max : worst)
    for (std::int64_t i = 0; i < n; ++i) worst = std::max(worst, family_sum(i));
  } else {
    // A regular cell with no bond broken sums the entries' constants in the order every family
    // does: that sum once.
    const GridBonds& gb = body.grid;
    const Lattice& L = body.lattice;
    double whole = 0;
    for (int k = 0; k < gb.entries; ++k) whole += body.c * gb.entry_coef[k] / body.stencil.len[k];
      // Only the interior's rows: on a strip the halo belongs to the neighbours.
#pragma omp parallel for schedule(static) reduction(max : worst)
    for (int r = int(body.interior_begin() / L.nx); r < int(body.interior_end() / L.nx); ++r) {
      const std::vector<std::uint64_t> any = gb.any_broken(r);
      for (int q = 0; q < L.nx; ++q) {
        const std::int64_t i = std::int64_t(r) * L.nx + q;
        if (!body.present(i)) continue;
        const bool regular = gb.edge_index[i] < 0 && !((any[q >> 6] >> (q & 63)) & 1);
        worst = std::max(worst, regular ? whole : family_sum(i));
      }
    }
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
