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

// sqrt(sum |F_free|^2 / sum |F_loaded|^2) over the present points (the relative residual the
// ADR and quasi-static tolerances bound), summed per fixed block in block order, over the
// strips too (core/comm.hpp). A positive `loaded_floor_sq` bounds sum |F_loaded|^2 from below:
// a quasi-static jump measures its residual against the largest load its path carried, since a
// specimen that fails in the jump carries next to nothing, against which no state settles
// (README "Quasi-static solver"). `loaded_sq`, if given, receives sum |F_loaded|^2.
inline double relative_residual(const Body& body, const Fields& f, const std::vector<double>& mx,
                                const std::vector<double>& my, std::int64_t block,
                                double loaded_floor_sq = 0, double* loaded_sq = nullptr) {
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
  const double sr = sums[0], sf = std::max(sums[1], loaded_floor_sq);
  if (loaded_sq) *loaded_sq = sums[1];
  return sf > 0 ? std::sqrt(sr / sf) : std::sqrt(sr);
}

}  // namespace pdp
