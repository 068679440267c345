// The family of every interior point of a uniform grid is one set of integer offsets: the
// stencil. Each entry carries the constants the force loop needs as scalars (docs/choices.md §7.1).
#pragma once

#include <vector>

namespace pdp {

// Partial volume factor of a neighbour at distance `len` (Eq. 28, with the band's upper limit
// delta + r as docs/model.md §1 corrects it; r = dx/2).
double partial_volume_factor(double len, double delta, double dx);

struct Stencil {
  // Entry k: neighbour at (i + di[k], j + dj[k]) cells; xi = (di, dj) * dx.
  std::vector<int> di, dj;
  std::vector<double> xi_x, xi_y, len, beta;  // m, m, m, - (partial volume factor)
  std::vector<int> mirror;                    // entry with (-di, -dj)
  int reach = 0;                              // max |di|, |dj| in cells

  int size() const { return static_cast<int>(di.size()); }
  // All offsets with beta > 0, i.e. |xi| < delta + dx/2, ordered by (dj, di).
  static Stencil build(double dx, int m);
};

}  // namespace pdp
