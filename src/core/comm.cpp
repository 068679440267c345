#include "core/comm.hpp"

#include "core/body.hpp"

namespace pdp::comm {

void exchange_halo(const Body& body, std::vector<double>& a, std::vector<double>& b) {
  if (body.strip.split()) detail::exchange_halo(body, a, b);
}

void block_sums(const Body& body, const std::vector<const std::vector<double>*>& columns,
                double* totals) {
  const int width = int(columns.size());
  const std::size_t blocks = columns.empty() ? 0 : columns[0]->size();
  // Serial: every block, as the loops summed before strips existed.
  const std::size_t begin = body.strip.split() ? std::size_t(body.lattice.pad) : 0;
  const std::size_t end = body.strip.split() ? blocks - std::size_t(body.lattice.pad) : blocks;
  std::vector<double> items;
  items.reserve((end - begin) * std::size_t(width));
  for (std::size_t r = begin; r < end; ++r)
    for (const auto* c : columns) items.push_back((*c)[r]);
  ordered_sums(body.strip, items, width, totals);
}

}  // namespace pdp::comm
