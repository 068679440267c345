// The tangent of the internal forces at one state, bond by bond (filled by tangent_stiffness in
// solvers/force_loop.hpp), and its product J v. The Newton step's state does not change during
// its GMRES solve, so the law (stretch, square root, envelope piece, history) is evaluated once
// per step, and each of the step's products is a pure stencil pass of four multiply-adds per
// bond that vectorises, whatever the law.
#pragma once

#include <cstdint>
#include <vector>

#include "core/body.hpp"

namespace pdp {

// K_b = d f_b / d(v_j - v_i) of each directed bond (symmetric: xx, xy, yy), stored in float:
// it only steers the Newton direction (the residual it corrects is evaluated in double), and
// float halves the stream each product reads. Uniform grid: row-major by row, stencil entry,
// column, so that a row's product reads its entries in one sequential sweep; mesh: CSR order.
struct BondStiffness {
  using Value = float;
  std::vector<Value> xx, xy, yy;

  void resize(const Body& body) {
    const auto slots = std::size_t(body.bond_slots());
    xx.resize(slots), xy.resize(slots), yy.resize(slots);
  }
  // Grid: the index of column 0 of row r, entry e.
  static std::int64_t grid_at(const Body& body, int r, int e) {
    return (std::int64_t(r) * body.stencil.size() + e) * body.lattice.nx;
  }
};

// (jx, jy) = J (vx, vy): sum over the bonds of point i of K_b (v_j - v_i).
void stiffness_product(const Body& body, const BondStiffness& k, const std::vector<double>& vx,
                       const std::vector<double>& vy, std::vector<double>& jx,
                       std::vector<double>& jy);

}  // namespace pdp
