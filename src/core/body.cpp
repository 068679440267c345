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
  for (std::int64_t i = interior_begin(); i < interior_end(); ++i)
    if (present(i))
      for_each_bond(i,
                    [&](std::int64_t, std::int64_t, double, double, double, double) { ++count; });
  return count;
}

}  // namespace pdp
