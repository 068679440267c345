// The strip decomposition (core/strip.hpp) without MPI: a strip's halo is one horizon deep
// (the stencil's reach, in rows), its cells are the whole body's, and with its halo filled
// from the whole body's displacements the force loop gives bitwise the whole body's forces,
// breakage and damage on the strip's own rows; a strip built from its window of rows alone
// (build_strip) is bitwise the strip cut from the whole body. The exchange itself runs under
// mpirun (tests/mpi/test_mpi.sh).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "materials/rock.hpp"
#include "model/build_body.hpp"
#include "solvers/force_loop.hpp"
#include "solvers/observables.hpp"

namespace pdp {
namespace {

Case flawed_case(int m) {
  Case c;
  c.specimen.width = 0.03;
  c.specimen.height = 0.04;
  c.grid.dx = 1e-3;
  c.grid.m = m;
  c.material.model = MaterialModel::Rock;
  FlawSpec straight;
  straight.length = 0.012;
  straight.angle_deg = 30;
  FlawSpec wide;  // removes points as well as cutting bonds
  wide.center = {0.0, 0.012};
  wide.length = 0.006;
  wide.width = 0.0021;
  c.flaws = {straight, wide};
  return c;
}

Body body_of(const Case& c) {
  const auto g = case_geometry(c);
  return build_body(c, g.specimen, g.flaws);
}

int stencil_rows(const Stencil& st) {
  int rows = 0;
  for (int k = 0; k < st.size(); ++k) rows = std::max(rows, std::abs(st.dj[k]));
  return rows;
}

TEST(Strip, HaloIsOneHorizonOfRows) {
  for (const int m : {2, 3, 4, 5}) {
    const Body whole = body_of(flawed_case(m));
    const Body s = cut_strip(whole, 1, 3);
    // The rows a point's family spans, so the halo holds every neighbour of the owned rows.
    EXPECT_EQ(s.strip.halo, stencil_rows(whole.stencil)) << "m = " << m;
    EXPECT_EQ(s.strip.halo, m) << "m = " << m;  // grid.m is whole: one horizon
    EXPECT_EQ(s.lattice.pad, s.strip.halo);
  }
}

TEST(Strip, StripsSplitTheInteriorAndHoldTheWholeBodysCells) {
  const Body whole = body_of(flawed_case(3));
  const Lattice& W = whole.lattice;
  for (const int ranks : {1, 2, 3, 5}) {
    const std::vector<int> b = strip_bounds(W.ny, W.pad, ranks);
    ASSERT_EQ(b.front(), W.pad);
    ASSERT_EQ(b.back(), W.ny - W.pad);
    for (int r = 0; r < ranks; ++r) {
      ASSERT_LT(b[r], b[r + 1]);
      const Body s = cut_strip(whole, r, ranks);
      EXPECT_EQ(s.strip.row0, b[r] - W.pad);
      EXPECT_EQ(s.lattice.ny, b[r + 1] - b[r] + 2 * W.pad);
      const std::int64_t c0 = std::int64_t(s.strip.row0) * W.nx;
      for (std::int64_t i = 0; i < s.n(); ++i) {
        ASSERT_EQ(s.x[i], whole.x[c0 + i]);
        ASSERT_EQ(s.y[i], whole.y[c0 + i]);
        ASSERT_EQ(s.region[i], whole.region[c0 + i]);
        for (int k = 0; k < s.stencil.size(); ++k)  // surface factors, flaw cuts, edge cells
          ASSERT_EQ(s.bond_coef(k * s.n() + i), whole.bond_coef(k * whole.n() + c0 + i));
      }
    }
  }
}

TEST(Strip, OwnedRowsComputeBitwiseAsTheWholeBody) {
  const Case c = flawed_case(3);
  Body whole = body_of(c);
  const RockIrreversibleLaw<> law(c.material);
  // Stretched along x in the upper half: bonds break there and not below.
  auto displace = [](const Body& b, Fields& f) {
    for (std::int64_t i = 0; i < b.n(); ++i) f.ux[i] = (b.y[i] > 0 ? 4e-3 : 2e-4) * b.x[i];
  };
  std::vector<std::vector<Body>> strips;  // cut before the whole body breaks bonds
  for (const int ranks : {2, 3}) {
    strips.emplace_back();
    for (int r = 0; r < ranks; ++r) strips.back().push_back(cut_strip(whole, r, ranks));
  }
  Fields fw(whole.n());
  displace(whole, fw);
  auto hw = zeroed_history<RockIrreversibleLaw<>::History>(whole.bond_slots());
  const std::int64_t broken = internal_forces(whole, law, hw, fw);
  ASSERT_GT(broken, 100);
  const PointObservables ow = point_observables(whole, law, hw, fw, true, false, true);

  for (auto& bodies : strips) {
    const int ranks = int(bodies.size());
    std::int64_t broken_sum = 0;
    for (int r = 0; r < ranks; ++r) {
      Body& s = bodies[r];
      const std::int64_t c0 = std::int64_t(s.strip.row0) * s.lattice.nx;
      Fields fs(s.n());
      displace(s, fs);  // halo included: what the exchange fills in
      auto hs = zeroed_history<RockIrreversibleLaw<>::History>(s.bond_slots());
      broken_sum += internal_forces(s, law, hs, fs);
      const PointObservables os = point_observables(s, law, hs, fs, true, false, true);
      for (std::int64_t i = s.interior_begin(); i < s.interior_end(); ++i) {
        ASSERT_EQ(fs.fx[i], fw.fx[c0 + i]) << "rank " << r << " of " << ranks;
        ASSERT_EQ(fs.fy[i], fw.fy[c0 + i]);
        ASSERT_EQ(os.damage[i], ow.damage[c0 + i]);
        ASSERT_EQ(os.energy[i], ow.energy[c0 + i]);
        for (int k = 0; k < s.stencil.size(); ++k)
          ASSERT_EQ(s.bond_coef(k * s.n() + i), whole.bond_coef(k * whole.n() + c0 + i));
      }
    }
    EXPECT_EQ(broken_sum, broken) << ranks << " ranks";
  }
}

// Every array of strip a against strip b, bit for bit.
void expect_same_strip(const Body& a, const Body& b, const std::string& what) {
  ASSERT_EQ(a.n(), b.n()) << what;
  EXPECT_EQ(a.lattice.ny, b.lattice.ny) << what;
  EXPECT_EQ(a.lattice.y0, b.lattice.y0) << what;
  EXPECT_EQ(a.strip.row0, b.strip.row0) << what;
  EXPECT_EQ(a.x, b.x) << what;
  EXPECT_EQ(a.y, b.y) << what;
  EXPECT_EQ(a.volume, b.volume) << what;
  EXPECT_EQ(a.region, b.region) << what;
  EXPECT_EQ(a.family_volume, b.family_volume) << what;
  EXPECT_EQ(a.edge_nx, b.edge_nx) << what;
  EXPECT_EQ(a.edge_ny, b.edge_ny) << what;
  EXPECT_EQ(a.grid.broken, b.grid.broken) << what;  // absent neighbours and flaw cuts
  EXPECT_EQ(a.grid.entry_coef, b.grid.entry_coef) << what;
  EXPECT_EQ(a.grid.edge_index, b.grid.edge_index) << what;
  EXPECT_EQ(a.grid.edge_coef, b.grid.edge_coef) << what;  // surface-corrected coefficients
  EXPECT_EQ(a.grid.run_offsets, b.grid.run_offsets) << what;
  ASSERT_EQ(a.grid.runs.size(), b.grid.runs.size()) << what;
  for (std::size_t u = 0; u < a.grid.runs.size(); ++u) {
    EXPECT_EQ(a.grid.runs[u].begin, b.grid.runs[u].begin) << what;
    EXPECT_EQ(a.grid.runs[u].end, b.grid.runs[u].end) << what;
    EXPECT_EQ(a.grid.runs[u].first, b.grid.runs[u].first) << what;
  }
}

TEST(Strip, StripBuiltFromItsWindowIsTheWholeBodysStrip) {
  for (const int m : {2, 3, 4}) {
    for (const bool traction : {false, true}) {  // with and without boundary layers
      Case c = flawed_case(m);
      if (traction) c.loading.kind = LoadingKind::Traction;
      const auto g = case_geometry(c);
      const Body whole = build_body(c, g.specimen, g.flaws);
      ASSERT_GT(whole.prebroken, 0);
      for (const int ranks : {1, 2, 3, 5}) {
        std::int64_t prebroken = 0;
        for (int r = 0; r < ranks; ++r) {
          const std::optional<Body> s = build_strip(c, g.specimen, g.flaws, r, ranks);
          ASSERT_TRUE(s.has_value());
          expect_same_strip(*s, cut_strip(whole, r, ranks),
                            fmt::format("m {} traction {} rank {} of {}", m, traction, r, ranks));
          prebroken += s->prebroken;
        }
        EXPECT_EQ(prebroken, whole.prebroken) << "m " << m << ", " << ranks << " ranks";
      }
    }
  }
  // A perturbation draws over the whole body: no window.
  Case c = flawed_case(3);
  c.perturbation.seed = 7;
  c.perturbation.relative = 0.01;
  const auto g = case_geometry(c);
  EXPECT_FALSE(build_strip(c, g.specimen, g.flaws, 0, 2).has_value());
}

TEST(Strip, RefusesStripsThinnerThanTheHalo) {
  const Body whole = body_of(flawed_case(3));
  const int rows = whole.lattice.ny - 2 * whole.lattice.pad;  // the interior
  EXPECT_NO_THROW(cut_strip(whole, 0, rows / 3));
  try {
    cut_strip(whole, 0, rows / 3 + 1);
    FAIL() << "strips of fewer rows than the halo were cut";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("fewer than the halo of 3 rows"), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace pdp
