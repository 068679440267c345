// Bond coefficients and breakage of the uniform grid, without 8 bytes per bond.
// On a uniform grid a bond's coefficient V_j beta (times the surface factor) depends on its
// stencil entry alone, except near the outline and flaws, where the two points' surface
// factors differ from the interior's (or a perturbation makes every bond differ). So:
//  * entry_coef[k]: the coefficient of entry k between two regular cells, the same double the
//    per-bond formula gives there;
//  * edge cells: the present cells with a bond whose coefficient is not entry_coef[k]; they
//    keep every coefficient of their family, entry-major (edge_coef[k * edge_cells + e]),
//    numbered row-major so that a run of edge cells along a row is contiguous;
//  * broken: one bit per bond, set for bonds cut by a flaw, bonds to absent cells and bonds
//    broken since, stored per (entry, row) in whole 64-bit words so that threads owning
//    different rows never write the same word.
// A bond's current coefficient is then broken ? 0 : intact_coef(k, i), bitwise the value the
// per-bond array held (tested in tests/core/test_grid_bonds.cpp).
#pragma once

#include <cstdint>
#include <vector>

namespace pdp {

// Word w of a row's column bits (`words` 64-bit words, bit q for column q) shifted by di
// columns, |di| < 64: its bit q is the row's bit q + di (0 past either end).
inline std::uint64_t shifted_word(const std::uint64_t* row, std::int64_t words, int di,
                                  std::int64_t w) {
  const auto at = [&](std::int64_t v) { return v >= 0 && v < words ? row[v] : std::uint64_t(0); };
  if (di == 0) return at(w);
  if (di > 0) return (at(w) >> di) | (at(w + 1) << (64 - di));
  return (at(w) << -di) | (at(w - 1) >> (64 + di));
}

struct GridBonds {
  // A stretch of one row's columns [begin, end) that are all regular (first = -1) or all edge
  // cells, the cell at `begin` being edge cell `first`.
  struct Run {
    std::int32_t begin, end, first;
  };

  int entries = 0;                       // stencil entries K
  std::int64_t rows = 0, cols = 0;       // lattice ny, nx
  std::int64_t words_per_row = 0;        // ceil(cols / 64)
  std::vector<double> entry_coef;        // K
  std::vector<std::uint64_t> broken;     // K * rows * words_per_row
  std::vector<std::int32_t> edge_index;  // per cell: its edge-cell number, -1 if regular
  std::int64_t edge_cells = 0;
  std::vector<double> edge_coef;          // K * edge_cells
  std::vector<std::int64_t> run_offsets;  // rows + 1: runs of row r are [run_offsets[r], ...[r+1])
  std::vector<Run> runs;

  // All cells regular, no bond broken yet.
  void reset(int K, std::int64_t ny, std::int64_t nx) {
    entries = K;
    rows = ny;
    cols = nx;
    words_per_row = (nx + 63) / 64;
    entry_coef.assign(K, 0.0);
    broken.assign(std::size_t(K * ny * words_per_row), 0);
    edge_index.assign(std::size_t(ny * nx), -1);
    edge_cells = 0;
    edge_coef.clear();
  }

  std::uint64_t* words(int k, std::int64_t row) {
    return broken.data() + (k * rows + row) * words_per_row;
  }
  const std::uint64_t* words(int k, std::int64_t row) const {
    return broken.data() + (k * rows + row) * words_per_row;
  }
  bool is_broken(int k, std::int64_t row, std::int64_t col) const {
    return (words(k, row)[col >> 6] >> (col & 63)) & 1;
  }
  void set_broken(int k, std::int64_t row, std::int64_t col) {
    words(k, row)[col >> 6] |= std::uint64_t(1) << (col & 63);
  }
  // Per column of `row`, as bits in words_per_row words: whether any of the cell's bonds is
  // broken (for the loops that treat a whole regular family once).
  std::vector<std::uint64_t> any_broken(std::int64_t row) const {
    std::vector<std::uint64_t> any(std::size_t(words_per_row), 0);
    for (int k = 0; k < entries; ++k) {
      const std::uint64_t* w = words(k, row);
      for (std::int64_t v = 0; v < words_per_row; ++v) any[v] |= w[v];
    }
    return any;
  }
  // The coefficient of entry k of `cell` while intact.
  double intact_coef(int k, std::int64_t cell) const {
    const std::int32_t e = edge_index[cell];
    return e < 0 ? entry_coef[k] : edge_coef[std::size_t(k * edge_cells + e)];
  }
  // Numbers the cells flagged in `edge` (row-major), sizes edge_coef and builds the runs of
  // columns [pad, cols - pad) of every row.
  void index_edges(const std::vector<std::uint8_t>& edge, int pad);
};

}  // namespace pdp
