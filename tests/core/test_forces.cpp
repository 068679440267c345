// Properties of the force loop: Newton's third law, and no dependence on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <omp.h>

#include "io/case_toml.hpp"
#include "model/build_body.hpp"
#include "solvers/force_model.hpp"
#include "solvers/run.hpp"

namespace pdp {
namespace {

Case small_plate() {
  Case c;
  c.specimen.width = 0.03;
  c.specimen.height = 0.05;
  c.grid.dx = 1e-3;
  c.grid.m = 3;
  c.material.model = MaterialModel::Pmb;
  c.material.s0 = 2e-3;
  c.loading.kind = LoadingKind::Displacement;
  c.loading.rate = 2e-7;
  c.solver.kind = SolverKind::Adr;
  c.solver.steps = 300;
  return c;
}

Body body_of(const Case& c) {
  const auto g = case_geometry(c);
  return build_body(c, g.specimen, g.flaws);
}

}  // namespace

TEST(ForceLoop, InternalForcesSumToZero) {
  const Case c = small_plate();
  Body b = body_of(c);
  Fields f(b.n());
  // A smooth, non-uniform deformation large enough to break some bonds.
  for (std::int64_t i = 0; i < b.n(); ++i) {
    if (!b.present(i)) continue;
    f.ux[i] = 1e-5 * std::sin(300 * b.x[i] + 50 * b.y[i]);
    f.uy[i] = 3e-5 * std::cos(200 * b.y[i]) + 2e-3 * b.x[i] * b.x[i];
  }
  auto forces = make_force_model(c.material, b);
  const auto broken = forces->compute(f);
  double sx = 0, sy = 0, scale = 0;
  for (std::int64_t i = 0; i < b.n(); ++i) {
    sx += f.fx[i] * b.volume[i];
    sy += f.fy[i] * b.volume[i];
    scale += (std::abs(f.fx[i]) + std::abs(f.fy[i])) * b.volume[i];
  }
  EXPECT_GT(scale, 0);
  EXPECT_GT(broken, 0);  // breakage is symmetric too: both ends of a bond break together
  EXPECT_EQ(broken % 2, 0);
  EXPECT_LT(std::abs(sx) / scale, 1e-13);
  EXPECT_LT(std::abs(sy) / scale, 1e-13);
}

TEST(ForceLoop, SameResultWithOneAndTwoThreads) {
  const Case c = small_plate();
  std::vector<double> ux[2], uy[2];
  std::int64_t broken[2];
  const int saved = omp_get_max_threads();
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    Simulation sim(c, body_of(c));
    StepRecord last;
    for (int s = 0; s < c.solver.steps; ++s) last = sim.advance();
    ux[t] = sim.fields().ux;
    uy[t] = sim.fields().uy;
    broken[t] = last.broken;
  }
  omp_set_num_threads(saved);
  EXPECT_GT(broken[0], 0);
  EXPECT_EQ(broken[0], broken[1]);
  EXPECT_EQ(ux[0], ux[1]);  // bitwise: per-point sums in a fixed order, row-ordered reductions
  EXPECT_EQ(uy[0], uy[1]);
}

}  // namespace pdp
