// Which path of the uniform grid's force loop each 64-bond chunk takes (solvers/force_loop.hpp:
// the band, whether through a run of chunks, span_forces, or one chunk, chunk_forces; or the
// full law), counted once off the hot path: how much of a step the full law costs in a
// damaged state (`pdpipe bench --prestrain`).
#pragma once

#include <algorithm>
#include <cstdint>

#include "core/body.hpp"
#include "materials/bond_law.hpp"
#include "solvers/fields.hpp"
#include "solvers/force_loop.hpp"

namespace pdp {

// Over the chunks the force loop evaluates (not all broken): those whose bonds all take the
// linear band, and the rest, which run the full law; over their bonds not broken: those whose
// history is no longer fresh.
struct LawPaths {
  std::int64_t chunks = 0, law_chunks = 0;
  std::int64_t bonds = 0, stale_bonds = 0;
};

// At the displacements ux, uy, with the history as the last evaluation left it. A law without
// a linear band runs the full law in every chunk; a mesh has no chunks (all zero).
template <BondLaw Law>
LawPaths law_paths(const Body& body, const Law& law,
                   const HistoryArray<typename Law::History>& hist, const double* ux,
                   const double* uy) {
  LawPaths p;
  if (body.is_mesh()) return p;
  const Lattice& L = body.lattice;
  const Stencil& st = body.stencil;
  const std::int64_t n = body.n();
  for (int k = 0; k < st.size(); ++k)
    for (int r = L.pad; r < L.ny - L.pad; ++r) {
      const std::int64_t row0 = std::int64_t(r) * L.nx, end = L.nx - L.pad;
      for (std::int64_t lo = L.pad; lo < end; lo += 64) {
        std::int64_t intact = 0, stale = 0, outside = 0;
        for (std::int64_t q = lo; q < std::min<std::int64_t>(lo + 64, end); ++q) {
          if (body.grid.is_broken(k, r, q)) continue;
          ++intact;
          const std::int64_t i = row0 + q, j = i + body.offset[k];
          if constexpr (LinearBand<Law>) {
            if constexpr (Law::kHasHistory) stale += !law.fresh(hist[std::size_t(k * n + i)]);
            const double ex = st.xi_x[k] + ux[j] - ux[i], ey = st.xi_y[k] + uy[j] - uy[i];
            const double s = bond_stretch(st.xi_x[k], st.xi_y[k], st.len[k], ux[j] - ux[i],
                                          uy[j] - uy[i], std::sqrt(ex * ex + ey * ey));
            outside += !(s >= law.band_lo() && s <= law.band_hi());
          }
        }
        if (intact == 0) continue;
        ++p.chunks;
        p.law_chunks += !LinearBand<Law> || stale + outside > 0;
        p.bonds += intact;
        p.stale_bonds += stale;
      }
    }
  return p;
}

}  // namespace pdp
