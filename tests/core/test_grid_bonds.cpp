// The uniform grid's compact bonds (core/grid_bonds.hpp): every bond's coefficient, as
// Body::bond_coef gives it, is bitwise the one of a per-bond array built the plain way (V_j beta,
// 0 where cut or absent, times the perturbation, then the surface correction with the pair mean
// of the two points' factors), on flawed, corrected and perturbed bodies; the interior needs no
// storage; and broken bits survive a checkpoint.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <sstream>

#include "model/build_body.hpp"
#include "solvers/run.hpp"

namespace pdp {
namespace {

Case flawed_case() {
  Case c;
  c.specimen.width = 0.03;
  c.specimen.height = 0.04;
  c.grid.dx = 1e-3;
  c.grid.m = 3;
  c.material.model = MaterialModel::Rock;
  c.loading.rate = -5e-7;
  FlawSpec straight;
  straight.length = 0.012;
  straight.angle_deg = 30;
  FlawSpec wide;
  wide.center = {0.0, 0.012};
  wide.length = 0.006;
  wide.width = 0.0021;  // removes points as well as cutting bonds
  c.flaws = {straight, wide};
  return c;
}

Body body_of(const Case& c) {
  const auto g = case_geometry(c);
  return build_body(c, g.specimen, g.flaws);
}

// The per-bond array the plain way, on the lattice, regions and stencil of `body`.
std::vector<double> reference_coefs(const Body& body, const Case& c) {
  const auto geo = case_geometry(c);
  const Stencil& st = body.stencil;
  const std::int64_t n = body.n();
  const int K = st.size();
  std::vector<double> coef(std::size_t(K) * n, 0.0);
  for (std::int64_t i = 0; i < n; ++i) {
    if (!body.present(i)) continue;
    for (int k = 0; k < K; ++k) {
      const std::int64_t j = i + body.offset[k];
      if (!body.present(j)) continue;
      if (geo.flaws.cuts(body.x[i], body.y[i], body.x[j], body.y[j])) continue;
      coef[k * n + i] = body.volume[j] * st.beta[k];
    }
  }
  if (c.perturbation.seed != 0) {
    std::mt19937_64 random(c.perturbation.seed);
    for (double& v : coef)
      v *= 1.0 + c.perturbation.relative * (double(random() >> 11) * 0x1.0p-52 - 1.0);
  }
  if (!c.solver.surface_correction) return coef;
  const double eps = 1e-3, E = c.material.E, nu = c.material.nu;
  const double wcl = E * eps * eps / (2.0 * (1.0 - nu * nu));
  std::vector<double> gx(n, 1.0), gy(n, 1.0);
  for (std::int64_t i = 0; i < n; ++i) {
    if (!body.present(i)) continue;
    double w[2] = {0, 0};
    for (int axis = 0; axis < 2; ++axis)
      for (int k = 0; k < K; ++k) {
        if (!body.present(i + body.offset[k])) continue;
        const double ex = st.xi_x[k] * (axis == 0 ? 1.0 + eps : 1.0);
        const double ey = st.xi_y[k] * (axis == 1 ? 1.0 + eps : 1.0);
        const double s = std::sqrt(ex * ex + ey * ey) / st.len[k] - 1.0;
        w[axis] += 0.5 * (0.5 * body.c * s * s * st.len[k]) * coef[k * n + i];
      }
    if (w[0] <= 0 || w[1] <= 0) continue;
    gx[i] = wcl / w[0];
    gy[i] = wcl / w[1];
  }
  std::vector<double> out = coef;
  for (std::int64_t i = 0; i < n; ++i)
    for (int k = 0; k < K; ++k) {
      double& v = out[k * n + i];
      if (v == 0.0) continue;
      const std::int64_t j = i + body.offset[k];
      const double Gx = 0.5 * (gx[i] + gx[j]), Gy = 0.5 * (gy[i] + gy[j]);
      const double a = st.xi_x[k] / st.len[k] / Gx, b = st.xi_y[k] / st.len[k] / Gy;
      v /= std::sqrt(a * a + b * b);
    }
  return out;
}

void expect_bitwise(const Body& body, const std::vector<double>& ref) {
  ASSERT_EQ(std::int64_t(ref.size()), body.bond_slots());
  std::int64_t differ = 0, intact = 0;
  for (std::int64_t b = 0; b < body.bond_slots(); ++b) {
    const double v = body.bond_coef(b);
    differ += std::memcmp(&v, &ref[b], sizeof v) != 0;
    intact += ref[b] != 0.0;
  }
  EXPECT_EQ(differ, 0) << "of " << body.bond_slots() << " slots";
  EXPECT_GT(intact, 0);
  // for_each_bond hands out the same coefficient.
  for (std::int64_t i = 0; i < body.n(); ++i)
    if (body.present(i))
      body.for_each_bond(i, [&](std::int64_t b, std::int64_t, double, double, double, double,
                                double cf) { ASSERT_EQ(cf, ref[b]) << "bond " << b; });
}

TEST(GridBonds, CoefficientsEqualThePerBondArrayOnAFlawedCorrectedBody) {
  const Case c = flawed_case();
  const Body body = body_of(c);
  EXPECT_GT(body.prebroken, 0);
  expect_bitwise(body, reference_coefs(body, c));
  // Only cells near the outline and the flaws store their coefficients.
  EXPECT_GT(body.grid.edge_cells, 0);
  EXPECT_LT(body.grid.edge_cells, body.points());
}

// The setup's word-wise and whole-family shortcuts (model/build_body.cpp, Body::bonds,
// ExplicitIntegrator::stable_dt) give what the plain per-bond loops give, bitwise: family
// volumes, flaw cuts, the bond count and the stable time step.
TEST(GridBonds, SetupEqualsThePlainPerBondLoopsOnAFlawedCorrectedBody) {
  const Case c = flawed_case();
  const Body body = body_of(c);
  const auto geo = case_geometry(c);
  const Stencil& st = body.stencil;
  std::int64_t bonds = 0, cut = 0, differ = 0;
  double worst = 0;
  // The products first, so that g++ cannot fuse them into the sums (the setup adds rounded
  // V_j beta, as the per-bond loop always did).
  std::vector<double> vb(st.size());
  const double volume = c.grid.dx * c.grid.dx * c.specimen.thickness;  // V_j of every cell
  for (int k = 0; k < st.size(); ++k) vb[k] = volume * st.beta[k];
  for (std::int64_t i = 0; i < body.n(); ++i) {
    if (!body.present(i)) continue;
    double family = 0, sum = 0;
    for (int k = 0; k < st.size(); ++k) {
      const std::int64_t j = i + body.offset[k];
      if (!body.present(j)) continue;
      ++bonds;
      family += vb[k];
      cut += geo.flaws.cuts(body.x[i], body.y[i], body.x[j], body.y[j]);
      sum += body.c * body.bond_coef(k * body.n() + i) / st.len[k];
    }
    differ += std::memcmp(&family, &body.family_volume[i], sizeof family) != 0;
    worst = std::max(worst, sum);
  }
  EXPECT_EQ(differ, 0);
  EXPECT_GT(cut, 0);
  EXPECT_EQ(body.prebroken, cut);
  EXPECT_EQ(body.bonds(), bonds);
  EXPECT_EQ(ExplicitIntegrator::stable_dt(body, c.material.density),
            std::sqrt(2.0 * c.material.density / worst));
}

TEST(GridBonds, CoefficientsEqualThePerBondArrayUncorrectedAndPerturbed) {
  Case c = flawed_case();
  c.solver.surface_correction = false;
  const Body plain = body_of(c);
  expect_bitwise(plain, reference_coefs(plain, c));
  EXPECT_EQ(plain.grid.edge_cells, 0);  // every intact bond is its entry's V_j beta
  c.solver.surface_correction = true;
  c.perturbation = {1e-9, 11};
  const Body perturbed = body_of(c);
  expect_bitwise(perturbed, reference_coefs(perturbed, c));
  EXPECT_EQ(perturbed.grid.edge_cells, perturbed.points());
}

TEST(GridBonds, BrokenBitsSurviveACheckpoint) {
  Case c = flawed_case();
  c.loading.rate = -2e-6;  // fast: bonds break at the flaw tips within the steps below
  c.solver.steps = 120;
  Simulation a(c, body_of(c));
  for (int s = 0; s < 80; ++s) a.advance();
  std::int64_t broken = 0;
  for (std::int64_t b = 0; b < a.body().bond_slots(); ++b) broken += a.body().bond_coef(b) == 0;
  std::stringstream saved;
  a.write_checkpoint(saved);
  Simulation b(c, body_of(c));
  b.read_checkpoint(saved);
  std::int64_t broken_b = 0;
  for (std::int64_t k = 0; k < b.body().bond_slots(); ++k) {
    ASSERT_EQ(a.body().bond_coef(k), b.body().bond_coef(k)) << "bond " << k;
    broken_b += b.body().bond_coef(k) == 0;
  }
  EXPECT_EQ(broken, broken_b);
  const Body fresh = body_of(c);
  std::int64_t broken_fresh = 0;
  for (std::int64_t k = 0; k < fresh.bond_slots(); ++k) broken_fresh += fresh.bond_coef(k) == 0;
  EXPECT_GT(broken, broken_fresh);  // the run broke bonds beyond the flaw cuts
  for (int s = 0; s < 40; ++s) {
    const StepRecord ra = a.advance(), rb = b.advance();
    ASSERT_EQ(std::memcmp(&ra.axial_stress, &rb.axial_stress, sizeof(double)), 0) << "step " << s;
  }
  EXPECT_EQ(a.fields().uy, b.fields().uy);
}

}  // namespace
}  // namespace pdp
