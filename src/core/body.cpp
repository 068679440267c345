#include "core/body.hpp"

#include <algorithm>

namespace pdp {

std::int64_t Body::points() const {
  return std::count_if(region.begin() + interior_begin(), region.begin() + interior_end(),
                       [](std::int8_t r) { return r != kAbsent; });
}

std::int64_t Body::bonds() const {
  if (csr) return std::int64_t(csr->j.size());
  std::int64_t count = 0;
  // Integer sums, the same for any thread count. A cell with no bit set has its whole family.
  // Only the interior's rows: on a strip the halo belongs to the neighbours.
  const int r0 = int(interior_begin() / lattice.nx), r1 = int(interior_end() / lattice.nx);
#pragma omp parallel for schedule(static) reduction(+ : count)
  for (int r = r0; r < r1; ++r) {
    const std::vector<std::uint64_t> any = grid.any_broken(r);
    for (int q = 0; q < lattice.nx; ++q) {
      const std::int64_t i = std::int64_t(r) * lattice.nx + q;
      if (!present(i)) continue;
      if (!((any[q >> 6] >> (q & 63)) & 1)) {
        count += stencil.size();
        continue;
      }
      for_each_bond(i,
                    [&](std::int64_t, std::int64_t, double, double, double, double) { ++count; });
    }
  }
  return count;
}

}  // namespace pdp
