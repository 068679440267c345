// Loads own their stress and strain measures: what each reports against what it applies.
#include <gtest/gtest.h>

#include <cmath>

#include "io/case_toml.hpp"
#include "io/run_table.hpp"
#include "model/build_body.hpp"
#include "solvers/run.hpp"

namespace pdp {
namespace {

Body body_of(const Case& c) {
  const auto g = case_geometry(c);
  return build_body(c, g.specimen, g.flaws);
}

std::vector<StepRecord> run(const Case& c) {
  Simulation sim(c, body_of(c));
  std::vector<StepRecord> rows;
  while (sim.step() < c.solver.steps) rows.push_back(sim.advance());
  return rows;
}

Case small_compression() {
  Case c;
  c.name = "rect";
  c.source = PDP_SOURCE_DIR "/tests/data/case.toml";  // a gmsh outline resolves from here
  c.specimen.width = 0.04;
  c.specimen.height = 0.08;
  c.grid.dx = 2e-3;
  c.grid.m = 3;
  c.material.model = MaterialModel::Pmb;
  c.material.s0 = 1.0;  // elastic
  c.loading.rate = -2e-7;
  c.solver.steps = 60;
  return c;
}

}  // namespace

// A gmsh outline's stress and strain are divided by its own extents, not by [specimen]
// width and height (80 x 160 mm by default, which halved this 40 x 80 mm rectangle's).
TEST(Loads, GmshOutlineReportsLikeTheSameRectangle) {
  const Case plain = small_compression();
  Case drawn = plain;
  drawn.specimen.geo = "rect-40x80.geo";
  drawn.specimen.width = 0.08;  // the defaults, which the outline must not use
  drawn.specimen.height = 0.16;
  const auto a = run(plain), b = run(drawn);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.back().axial_stress, 0);
  EXPECT_NEAR(b.back().axial_stress / a.back().axial_stress, 1.0, 1e-6);
  EXPECT_NEAR(b.back().axial_strain / a.back().axial_strain, 1.0, 1e-9);
}

// Traction runs report the axial stress their edge loads carry (compression positive) and
// the strain of the loaded edges; before, the stress was 0 on every row.
TEST(Loads, TractionReportsItsStressAndStrain) {
  Case c = small_compression();
  c.loading.kind = LoadingKind::Traction;
  c.loading.sigma_y = -4e6;
  c.loading.ramp_steps = 100;
  c.solver.steps = 400;
  const auto rows = run(c);
  EXPECT_NEAR(rows[49].axial_stress, 0.5 * 4e6, 1.0);  // the ramp at step 50 of 100
  EXPECT_NEAR(rows.back().axial_stress, 4e6, 1.0);
  // Strain of the loaded edges over the height: sigma/E within the surface effects.
  EXPECT_NEAR(rows.back().axial_strain / (4e6 / c.material.E), 1.0, 0.1);
}

// A gmsh disc under traction: the resultant on its upper half over its diameter (0.04 m),
// not over the default height 0.16 m.
TEST(Loads, MeshDiscTractionStressIsSigma) {
  Case c = load_case(PDP_SOURCE_DIR "/tests/data/disc-traction.toml");
  c.solver.steps = 2;
  const auto rows = run(c);
  EXPECT_NEAR(rows.back().axial_stress / 5e6, 1.0, 0.05);
}

// One peak, in the load's sense: a tension run's peak is its most tensile row.
TEST(Loads, PeakFollowsTheLoadsSense) {
  std::vector<StepRecord> rows(4);
  const double stress[] = {-1e6, -3e6, -2e6, 0.5e6};
  for (int i = 0; i < 4; ++i) {
    rows[i].step = i + 1;
    rows[i].axial_stress = stress[i];
    rows[i].axial_strain = -1e-4 * (i + 1);
  }
  const Peak t = find_peak(rows, Sense::Tension);
  EXPECT_EQ(t.step, 2);
  EXPECT_DOUBLE_EQ(t.stress_MPa, -3.0);
  const Peak c = find_peak(rows, Sense::Compression);
  EXPECT_EQ(c.step, 4);
  EXPECT_DOUBLE_EQ(c.stress_MPa, 0.5);
}

TEST(Loads, SenseOfTheCase) {
  Case c;
  c.loading.rate = 1e-8;
  EXPECT_EQ(load_sense(c.loading), Sense::Tension);
  c.loading.rate = -1e-8;
  EXPECT_EQ(load_sense(c.loading), Sense::Compression);
  c.loading.kind = LoadingKind::Traction;
  c.loading.sigma_y = 6e6;
  EXPECT_EQ(load_sense(c.loading), Sense::Tension);
  c.loading.sigma_y = 0;
  c.loading.sigma_x = -1e6;
  EXPECT_EQ(load_sense(c.loading), Sense::Compression);
}

// The refusal of a too-large explicit step prints the two numbers apart and recommends a
// step strictly below the stable one (before: "2.359e-07 s exceeds 2.359e-07 s; use
// solver.dt <= 2.359e-07").
TEST(Loads, ExplicitStepRefusalRecommendsAStableStep) {
  Case c = small_compression();
  c.solver.kind = SolverKind::Explicit;
  Body body = body_of(c);
  const double stable = ExplicitIntegrator::stable_dt(body, c.material.density);
  c.solver.dt = stable * (1 + 1e-9);
  try {
    Simulation sim(c, std::move(body));
    FAIL() << "an unstable step was accepted";
  } catch (const CaseError& e) {
    const std::string msg = e.what();
    const auto at = msg.find("use solver.dt = ");
    ASSERT_NE(at, std::string::npos) << msg;
    const double recommended = std::stod(msg.substr(at + 16));
    EXPECT_LT(recommended, stable) << msg;
    EXPECT_GT(recommended, 0.98 * stable) << msg;
    const auto first = msg.find(" s exceeds the stable time step ");
    ASSERT_NE(first, std::string::npos);
    const std::string a = msg.substr(12, first - 12);  // after "solver.dt = "
    const std::string b = msg.substr(first + 32, msg.find(" s of") - first - 32);
    EXPECT_NE(a, b) << msg;
  }
}

}  // namespace pdp
