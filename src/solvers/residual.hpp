// The relative residual shared by ADR and the quasi-static solver: the force on the free
// degrees of freedom against the force on the loaded ones (reactions and tractions).
#pragma once

#include <cstdint>
#include <vector>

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
