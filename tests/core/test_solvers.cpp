// The solvers against analytical results: ADR on the elastic tension plate, energy balance of
// explicit dynamics, the stable time step check.
#include <gtest/gtest.h>

#include <cmath>

#include "core/errors.hpp"
#include "io/case_toml.hpp"
#include "model/build_body.hpp"
#include "solvers/run.hpp"

namespace pdp {
namespace {

Body body_of(const Case& c) {
  const auto g = case_geometry(c);
  return build_body(c, g.specimen, g.flaws);
}

struct Strain {
  double xx, yy;
};

// Least-squares slope of v against p.
double slope(const std::vector<double>& p, const std::vector<double>& v) {
  double sp = 0, spp = 0, sv = 0, spv = 0;
  const double n = double(p.size());
  for (std::size_t q = 0; q < p.size(); ++q)
    sp += p[q], spp += p[q] * p[q], sv += v[q], spv += p[q] * v[q];
  return (n * spv - sp * sv) / (n * spp - sp * sp);
}

// Slopes of ux(x) and uy(y) over the specimen points at least `margin` from every edge.
Strain fitted_strain(const Simulation& sim, const Case& c, double margin) {
  const Body& b = sim.body();
  const Fields& f = sim.fields();
  std::vector<double> x, ux, y, uy;
  for (std::int64_t i = 0; i < b.n(); ++i) {
    if (b.region[i] != kSpecimen) continue;
    if (std::abs(b.x[i]) > c.specimen.width / 2 - margin) continue;
    if (std::abs(b.y[i]) > c.specimen.height / 2 - margin) continue;
    x.push_back(b.x[i]), ux.push_back(f.ux[i]), y.push_back(b.y[i]), uy.push_back(f.uy[i]);
  }
  return {slope(x, ux), slope(y, uy)};
}

}  // namespace

class PlateTension : public ::testing::TestWithParam<bool> {};

TEST_P(PlateTension, AdrReachesTheElasticSolution) {
  Case c = load_case(PDP_SOURCE_DIR "/cases/verification/plate-tension.toml");
  c.solver.surface_correction = GetParam();
  Simulation sim(c, body_of(c));
  StepRecord rec;
  double residual_at_100 = 0;
  for (int s = 0; s < c.solver.steps; ++s) {
    rec = sim.advance();
    if (rec.step == 100) residual_at_100 = rec.residual;
  }
  EXPECT_LT(rec.residual, 1e-8);  // converged
  EXPECT_LT(rec.residual, 1e-6 * residual_at_100);
  const double sigma = c.loading.sigma_x, E = c.material.E;
  const Strain e = fitted_strain(sim, c, 10 * c.grid.dx);
  const double ex = e.xx / (sigma / E), ey = e.yy / (-sigma / (3 * E));
  std::printf("surface correction %s: eps_xx = %.4f sigma/E, eps_yy = %.4f (-sigma/(3E))\n",
              GetParam() ? "on " : "off", ex, ey);
  if (GetParam()) {
    EXPECT_NEAR(ex, 1.0, 0.02);
    EXPECT_NEAR(ey, 1.0, 0.02);
  }
}
INSTANTIATE_TEST_SUITE_P(SurfaceCorrection, PlateTension, ::testing::Bool());

// solver.precision = "fp32": the same plate, its bonds in float. The fitted strains agree with
// the fp64 run's to 6e-5 (measured: 1.0e-5 and 2.9e-5) and so with the analytical answer as
// the fp64 run does; the float stretch computed naively, (|xi + eta| - |xi|)/|xi|, misses the
// bound (1.2e-4 and 2.3e-4, checked). ADR's residual stops at the float floor (3.4e-6).
TEST(PlateTension, Fp32MatchesFp64AndTheElasticSolution) {
  Case c = load_case(PDP_SOURCE_DIR "/cases/verification/plate-tension.toml");
  Strain e[2];
  double residual[2];
  for (int p = 0; p < 2; ++p) {
    c.solver.precision = p == 0 ? Precision::Fp64 : Precision::Fp32;
    Simulation sim(c, body_of(c));
    StepRecord rec;
    for (int s = 0; s < c.solver.steps; ++s) rec = sim.advance();
    e[p] = fitted_strain(sim, c, 10 * c.grid.dx);
    residual[p] = rec.residual;
  }
  const double sigma = c.loading.sigma_x, E = c.material.E;
  std::printf(
      "fp32: eps_xx = %.7f sigma/E (fp64 %.7f), eps_yy = %.7f (fp64 %.7f) "
      "-sigma/(3E), residual %.2g (fp64 %.2g)\n",
      e[1].xx / (sigma / E), e[0].xx / (sigma / E), e[1].yy / (-sigma / (3 * E)),
      e[0].yy / (-sigma / (3 * E)), residual[1], residual[0]);
  EXPECT_NEAR(e[1].xx / e[0].xx, 1.0, 6e-5);
  EXPECT_NEAR(e[1].yy / e[0].yy, 1.0, 6e-5);
  EXPECT_NEAR(e[1].xx / (sigma / E), 1.0, 0.02);
  EXPECT_NEAR(e[1].yy / (-sigma / (3 * E)), 1.0, 0.02);
  EXPECT_LT(residual[1], 1e-4);
}

// The quasi-static solver in fp32 at its smallest accepted tolerance (kFp32MinTolerance): the
// plate's increments converge as in fp64 and reach fp64's strains to float rounding.
TEST(PlateTension, QuasistaticFp32ConvergesAtItsToleranceFloor) {
  Case c = load_case(PDP_SOURCE_DIR "/cases/verification/plate-tension.toml");
  c.solver.kind = SolverKind::Quasistatic;
  c.solver.tolerance = kFp32MinTolerance;
  c.solver.max_increment = 0.5;  // traction factor: two increments
  c.solver.min_increment = 0.5;
  Strain e[2];
  for (int p = 0; p < 2; ++p) {
    c.solver.precision = p == 0 ? Precision::Fp64 : Precision::Fp32;
    Simulation sim(c, body_of(c));
    int increments = 0;
    while (!sim.finished()) {
      const StepRecord rec = sim.advance();
      EXPECT_LT(rec.residual, c.solver.tolerance);
      EXPECT_EQ(rec.cuts, 0);
      ++increments;
    }
    EXPECT_EQ(increments, 2);
    e[p] = fitted_strain(sim, c, 10 * c.grid.dx);
  }
  EXPECT_NEAR(e[1].xx / e[0].xx, 1.0, 1e-4);
  EXPECT_NEAR(e[1].yy / e[0].yy, 1.0, 1e-4);
}

TEST(ExplicitDynamics, SuddenTractionConservesEnergy) {
  // A step load on an undamaged PMB bar: the work of the (constant) edge traction must equal
  // kinetic + strain energy at every instant of the undamped motion.
  Case c;
  c.specimen.width = 0.06;
  c.specimen.height = 0.012;
  c.grid.dx = 1e-3;
  c.grid.m = 3;
  c.material.model = MaterialModel::Pmb;
  c.material.s0 = 1.0;
  c.loading.kind = LoadingKind::Traction;
  c.loading.sigma_x = 5e6;
  c.solver.kind = SolverKind::Explicit;
  Body body = body_of(c);
  c.solver.dt = 0.2 * ExplicitIntegrator::stable_dt(body, c.material.density);
  Simulation sim(c, std::move(body));
  const Body& b = sim.body();
  for (int s = 1; s <= 600; ++s) {
    sim.advance();
    if (s % 150) continue;
    const Fields& f = sim.fields();
    const auto obs = sim.observe(false, false, true);
    double work = 0, kinetic = 0, strain = 0;
    for (std::int64_t i = 0; i < b.n(); ++i) {
      if (!b.present(i)) continue;
      work += (f.bx[i] * f.ux[i] + f.by[i] * f.uy[i]) * b.volume[i];
      kinetic += 0.5 * c.material.density * (f.vx[i] * f.vx[i] + f.vy[i] * f.vy[i]) * b.volume[i];
      strain += obs.energy[i] * b.volume[i];
    }
    ASSERT_GT(work, 0);
    EXPECT_NEAR((kinetic + strain) / work, 1.0, 5e-3) << "step " << s;
  }
}

TEST(ExplicitDynamics, RefusesATimeStepAboveTheStableOne) {
  Case c;
  c.specimen.width = c.specimen.height = 0.02;
  c.grid.dx = 1e-3;
  c.material.model = MaterialModel::Pmb;
  c.loading.kind = LoadingKind::Traction;
  c.solver.kind = SolverKind::Explicit;
  Body body = body_of(c);
  const double stable = ExplicitIntegrator::stable_dt(body, c.material.density);
  c.solver.dt = 1.5 * stable;
  try {
    Simulation sim(c, std::move(body));
    FAIL() << "an unstable time step was accepted";
  } catch (const CaseError& e) {
    EXPECT_EQ(e.key(), "solver.dt");
    EXPECT_NE(std::string(e.what()).find("exceeds the stable time step"), std::string::npos);
  }
}

TEST(Adr, ToleranceIteratesEachIncrementToEquilibrium) {
  Case c;
  c.specimen.width = 0.02;
  c.specimen.height = 0.04;
  c.grid.dx = 1e-3;
  c.grid.m = 3;
  c.material.model = MaterialModel::Pmb;
  c.material.s0 = 1.0;
  c.loading.rate = -1e-7;
  c.solver.iterations_per_step = 20000;
  c.solver.tolerance = 1e-6;
  c.solver.steps = 3;
  Simulation sim(c, body_of(c));
  StepRecord rec;
  for (int s = 0; s < c.solver.steps; ++s) {
    rec = sim.advance();
    EXPECT_LT(rec.residual, c.solver.tolerance);
    EXPECT_GT(rec.iterations, 10);
    EXPECT_LT(rec.iterations, c.solver.iterations_per_step);
  }
  // In equilibrium the layers carry a stress proportional to the imposed strain.
  EXPECT_GT(rec.axial_stress, 0);
  EXPECT_NEAR(rec.axial_stress / rec.axial_strain / c.material.E, 1.0, 0.25);
}

}  // namespace pdp
