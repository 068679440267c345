// A sparse LDLT factor whose triangular solves run in parallel: the Newton-Krylov
// preconditioner (solvers/newton_krylov.hpp), applied once per GMRES product, where serial
// solves were about half of a Newton step's wall time.
//
// One level of nested dissection: the degrees of freedom are split by a key (the height of
// their point) into kParts bands of equal size, and those with a matrix entry into a lower
// band form the separator, numbered last. The bands are then uncoupled, so each band's block
// of L (fill-reducing AMD order within the band) has rows only in its band and in the
// separator: the forward solve runs the bands in parallel, each adding its separator terms
// into a buffer of its own (the buffers summed in band order), then the separator serially;
// the backward solve runs the separator first, then the bands in parallel. This is the exact
// factor of the same matrix in another order, so it preconditions as well as one global AMD
// factor; the band count is a constant, not the thread count, so the answer does not depend
// on the thread count.
//
// The factor is computed in double (a near-rigid mode has a pivot of 1e-8 of the mean diagonal,
// below float's resolution) and kept in float for the solves, which only precondition and are
// bound by the factor's memory stream.
#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/SparseCore>

namespace pdp {

class SplitLdlt {
 public:
  static constexpr int kParts = 2;  // bands: the separator's serial share grows with their number

  // Factorises the symmetric positive definite P (both triangles stored), its degree of
  // freedom d in band order of key[d]. Throws std::runtime_error if P is not factorisable.
  void factorize(const Eigen::SparseMatrix<double>& P, const std::vector<double>& key);
  // z = P^-1 r.
  void solve(const std::vector<double>& r, std::vector<double>& z);

  std::int64_t entries() const { return std::int64_t(value_.size()); }  // of L, strictly lower
  int separator() const { return int(perm_.size()) - begin_[kParts]; }  // its degrees of freedom

 private:
  std::vector<int> perm_;                // y[perm_[d]] = b[d]: the elimination position of d
  std::vector<int> begin_;               // first position of each band, then of the separator
  std::vector<int> col_, split_, row_;   // L's column starts, first separator row, row indices
  std::vector<float> value_, inv_diag_;  // L (unit diagonal implied), D inverted
  std::vector<float> work_, sep_;        // y; the bands' separator sums, kParts x separator
};

}  // namespace pdp
