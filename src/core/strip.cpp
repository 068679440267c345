#include "core/strip.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

#include "core/body.hpp"

namespace pdp {

std::vector<int> strip_bounds(int ny, int pad, int ranks) {
  const int rows = ny - 2 * pad;
  std::vector<int> b(std::size_t(ranks + 1));
  for (int r = 0; r <= ranks; ++r) b[r] = pad + int(std::int64_t(rows) * r / ranks);
  return b;
}

namespace {
template <class T>
std::vector<T> cells(const std::vector<T>& v, std::int64_t begin, std::int64_t end) {
  if (v.empty()) return {};
  return std::vector<T>(v.begin() + begin, v.begin() + end);
}
// Frees a window's array once its strip has its copy (spent: the window may be consumed), so
// that the peak memory of the cut is the window and one array, not the window and the strip.
template <class T>
void release(std::vector<T>& v) {
  std::vector<T>().swap(v);
}

// `spent`: null, or `whole` itself, whose arrays may be freed.
Body cut(const Body& whole, const Lattice& W, int base, int rank, int ranks, Body* spent);
}  // namespace

void require_uniform_grid(bool mesh) {
  if (mesh)
    throw std::runtime_error(
        "grid.kind = \"mesh\" runs on one MPI rank only; run it without mpirun (or with -np 1), "
        "or use grid.kind = \"uniform\"");
}

Body cut_strip(const Body& whole, int rank, int ranks) {
  return cut(whole, whole.lattice, 0, rank, ranks, nullptr);
}

Body cut_strip(Body&& window, const Lattice& W, int base, int rank, int ranks) {
  return cut(window, W, base, rank, ranks, &window);
}

namespace {
Body cut(const Body& whole, const Lattice& W, int base, int rank, int ranks, Body* spent) {
  require_uniform_grid(whole.is_mesh());
  const int pad = W.pad;
  const std::vector<int> bounds = strip_bounds(W.ny, pad, ranks);
  const int fewest = (W.ny - 2 * pad) / ranks;
  if (fewest < pad)
    throw std::runtime_error(fmt::format(
        "{} MPI ranks split the lattice's {} rows into strips of {} rows, fewer than the halo "
        "of {} rows (one horizon); use at most {} ranks for this grid",
        ranks, W.ny - 2 * pad, fewest, pad, std::max(1, (W.ny - 2 * pad) / pad)));
  const int r0 = bounds[rank] - pad, r1 = bounds[rank + 1] + pad;  // held rows, halo included
  // The same rows of the body at hand (`whole` holds the lattice's rows from `base` on).
  const std::int64_t nx = W.nx, c0 = std::int64_t(r0 - base) * nx,
                     c1 = std::int64_t(r1 - base) * nx;
  if (r0 < base || r1 - base > whole.lattice.ny)
    throw std::logic_error("cut_strip: the body does not hold the strip's rows");

  Body s;
  s.lattice = W;
  s.lattice.ny = r1 - r0;
  s.lattice.y0 = W.y(r0);
  s.stencil = whole.stencil;
  s.offset = whole.offset;
  s.c = whole.c;
  s.thickness = whole.thickness;
  s.horizon = whole.horizon;
  s.x = cells(whole.x, c0, c1);
  if (spent) release(spent->x);
  s.y = cells(whole.y, c0, c1);
  if (spent) release(spent->y);
  s.volume = cells(whole.volume, c0, c1);
  if (spent) release(spent->volume);
  s.region = cells(whole.region, c0, c1);
  if (spent) release(spent->region);
  s.family_volume = cells(whole.family_volume, c0, c1);
  if (spent) release(spent->family_volume);
  s.edge_nx = cells(whole.edge_nx, c0, c1);
  if (spent) release(spent->edge_nx);
  s.edge_ny = cells(whole.edge_ny, c0, c1);
  if (spent) release(spent->edge_ny);
  s.prebroken = whole.prebroken;
  s.outline_box = whole.outline_box;
  s.strip = Strip{rank, ranks, r0, W.ny, pad};

  const GridBonds& wg = whole.grid;
  GridBonds& g = s.grid;
  const int K = wg.entries;
  g.entries = K;
  g.rows = r1 - r0;
  g.cols = wg.cols;
  g.words_per_row = wg.words_per_row;
  g.entry_coef = wg.entry_coef;
  g.broken.resize(std::size_t(K * g.rows * g.words_per_row));
  for (int k = 0; k < K; ++k)
    std::copy(wg.words(k, r0 - base), wg.words(k, r1 - base), g.words(k, 0));
  if (spent) release(spent->grid.broken);
  // Edge cells are numbered row-major, so those of the held rows are one range [e0, e1).
  g.edge_index = cells(wg.edge_index, c0, c1);
  if (spent) release(spent->grid.edge_index);
  std::int32_t e0 = -1, e1 = -1;
  for (const std::int32_t e : g.edge_index)
    if (e >= 0) {
      if (e0 < 0) e0 = e;
      e1 = e + 1;
    }
  g.edge_cells = e0 < 0 ? 0 : e1 - e0;
  for (std::int32_t& e : g.edge_index)
    if (e >= 0) e -= e0;
  g.edge_coef.resize(std::size_t(K * g.edge_cells));
  for (int k = 0; k < K; ++k)
    for (std::int64_t e = 0; e < g.edge_cells; ++e)
      g.edge_coef[std::size_t(k * g.edge_cells + e)] =
          wg.edge_coef[std::size_t(k * wg.edge_cells + e0 + e)];
  if (spent) release(spent->grid.edge_coef);
  // Runs of the owned rows only: the force loop walks no other (the padding has none either).
  g.run_offsets.assign(std::size_t(g.rows + 1), 0);
  g.runs.clear();
  for (std::int64_t r = 0; r < g.rows; ++r) {
    g.run_offsets[r] = std::int64_t(g.runs.size());
    if (r < pad || r >= g.rows - pad) continue;
    const std::int64_t wr = r0 - base + r;
    for (std::int64_t u = wg.run_offsets[wr]; u < wg.run_offsets[wr + 1]; ++u) {
      GridBonds::Run run = wg.runs[u];
      if (run.first >= 0) run.first -= e0;
      g.runs.push_back(run);
    }
  }
  g.run_offsets[g.rows] = std::int64_t(g.runs.size());
  return s;
}
}  // namespace

}  // namespace pdp
