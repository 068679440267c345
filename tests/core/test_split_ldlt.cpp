// The Newton preconditioner's factor (solvers/split_ldlt.hpp): the bands' parallel solves give
// P^-1 r, the separator is one layer of the graph, and 1 and 2 threads give the same bits.
#include <gtest/gtest.h>

#include <omp.h>

#include <Eigen/SparseCholesky>

#include "solvers/split_ldlt.hpp"

namespace pdp {
namespace {

// A 9-point stencil on an nx x ny grid (the short-range stiffness's pattern, bonds up to
// 1.5 dx), diagonally dominant so SPD; degrees of freedom numbered by column first, so the
// split by height is not the numbering's.
struct Grid {
  int nx, ny;
  Eigen::SparseMatrix<double> P;
  std::vector<double> key;
  Grid(int nx_, int ny_) : nx(nx_), ny(ny_), P(nx_ * ny_, nx_ * ny_), key(nx_ * ny_) {
    std::vector<Eigen::Triplet<double>> t;
    auto id = [&](int x, int y) { return x * ny + y; };
    for (int x = 0; x < nx; ++x)
      for (int y = 0; y < ny; ++y) {
        key[id(x, y)] = y;
        double diag = 0.01 * (1 + (x * 7 + y * 3) % 5);
        for (int a = -1; a <= 1; ++a)
          for (int b = -1; b <= 1; ++b) {
            if ((a == 0 && b == 0) || x + a < 0 || x + a >= nx || y + b < 0 || y + b >= ny)
              continue;
            const double k = (a == 0 || b == 0) ? 1.0 : 0.5;
            t.emplace_back(id(x, y), id(x + a, y + b), -k);
            diag += k;
          }
        t.emplace_back(id(x, y), id(x, y), diag);
      }
    P.setFromTriplets(t.begin(), t.end());
  }
};

std::vector<double> some_vector(int m) {
  std::vector<double> r(m);
  for (int d = 0; d < m; ++d) r[d] = std::sin(0.37 * d) + 0.1 * (d % 3);
  return r;
}

}  // namespace

TEST(SplitLdlt, SolvesThroughBandsAndSeparator) {
  const Grid g(30, 40);
  SplitLdlt f;
  f.factorize(g.P, g.key);
  // The bands are split between two rows of the grid: the separator is the row above.
  EXPECT_EQ(f.separator(), g.nx);
  const std::vector<double> r = some_vector(g.nx * g.ny);
  std::vector<double> z;
  f.solve(r, z);
  // Against a double solve by Eigen: the float factor's rounding only.
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> exact(g.P);
  const Eigen::VectorXd ze = exact.solve(Eigen::Map<const Eigen::VectorXd>(r.data(), r.size()));
  double err = 0, ref = 0;
  for (std::size_t d = 0; d < r.size(); ++d)
    err += (z[d] - ze[d]) * (z[d] - ze[d]), ref += ze[d] * ze[d];
  EXPECT_LT(std::sqrt(err / ref), 1e-5);
}

TEST(SplitLdlt, SameBitsForOneAndTwoThreads) {
  const Grid g(25, 33);
  const std::vector<double> r = some_vector(g.nx * g.ny);
  const int saved = omp_get_max_threads();
  std::vector<double> z[2];
  for (int t = 0; t < 2; ++t) {
    omp_set_num_threads(t + 1);
    SplitLdlt f;
    f.factorize(g.P, g.key);
    f.solve(r, z[t]);
  }
  omp_set_num_threads(saved);
  EXPECT_EQ(z[0], z[1]);
}

}  // namespace pdp
