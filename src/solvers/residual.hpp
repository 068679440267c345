// The relative residual shared by ADR and the quasi-static solver: the force on the free
// degrees of freedom against the force on the loaded ones (reactions and tractions).
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/body.hpp"
#include "core/comm.hpp"
#include "solvers/fields.hpp"

namespace pdp {

// Adds point i's terms: `free_sq` += |F_free|^2, `loaded_sq` += |F_loaded|^2 (mx, my: 1 for a
// free degree of freedom, 0 for a prescribed one). The caller sums per fixed block, in block
// order, so the result does not depend on the thread count.
inline void add_residual_terms(const Fields& f, const std::vector<double>& mx,
                               const std::vector<double>& my, std::int64_t i, double& free_sq,
                               double& loaded_sq) {
  const double Fx = f.fx[i] + f.bx[i], Fy = f.fy[i] + f.by[i];
  free_sq += mx[i] * Fx * Fx + my[i] * Fy * Fy;
  loaded_sq += (1.0 - mx[i]) * f.fx[i] * f.fx[i] + (1.0 - my[i]) * f.fy[i] * f.fy[i] +
               f.bx[i] * f.bx[i] + f.by[i] * f.by[i];
}

}  // namespace pdp

namespace pdp {

// sqrt(free_sq / loaded_sq), loaded_sq raised to at least floor_sq (a quasi-static jump, and
// every increment after one, measures its residual against the largest loaded force of its
// path: a specimen failing in the jump carries next to nothing, against which no state
// settles; solvers/quasistatic.hpp); the plain norm when nothing is loaded.
inline double floored_ratio(double free_sq, double loaded_sq, double floor_sq = 0) {
  const double sf = std::max(loaded_sq, floor_sq);
  return sf > 0 ? std::sqrt(free_sq / sf) : std::sqrt(free_sq);
}

// sqrt(sum |F_free|^2 / sum |F_loaded|^2) over the present points (the relative residual the
// ADR and quasi-static tolerances bound), summed per fixed block in block order, over the
// strips too (core/comm.hpp), sum |F_loaded|^2 raised to at least floor_sq (floored_ratio).
// `loaded_sq`, if given, receives sum |F_loaded|^2 (a quasi-static jump, and every increment
// after one, measures its residual against the largest of the path: solvers/quasistatic.hpp).
inline double relative_residual(const Body& body, const Fields& f, const std::vector<double>& mx,
                                const std::vector<double>& my, std::int64_t block,
                                double* loaded_sq = nullptr, double floor_sq = 0) {
  const std::int64_t n = std::int64_t(f.ux.size());
  const std::int64_t blocks = (n + block - 1) / block;
  std::vector<double> res(blocks, 0.0), ref(blocks, 0.0);
#pragma omp parallel for schedule(static)
  for (std::int64_t r = 0; r < blocks; ++r) {
    double c = 0, d = 0;
    for (std::int64_t i = r * block; i < std::min(n, (r + 1) * block); ++i)
      if (body.region[i] != 0) add_residual_terms(f, mx, my, i, c, d);
    res[r] = c, ref[r] = d;
  }
  double sums[2];
  comm::block_sums(body, {&res, &ref}, sums);
  if (loaded_sq) *loaded_sq = sums[1];
  return floored_ratio(sums[0], sums[1], floor_sq);
}

}  // namespace pdp
