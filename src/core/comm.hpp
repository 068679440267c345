// The communicator layer of the strip decomposition (core/strip.hpp, docs/mpi.md): what the
// solvers and the run need from MPI, and nothing more. On one rank (a serial run, or a build
// without MPI: PDP_MPI off) every operation is local and no MPI function is called; the MPI
// side lives in comm_mpi.cpp alone (comm_serial.cpp stands in without MPI).
// Sums are reduced in a fixed order that does not depend on the number of ranks: each rank
// hands its own items (per-row partial sums, or per-point terms) in the whole body's order,
// rank 0 adds all of them in that order, as the serial loop does, and every rank gets the
// totals. The results are then bitwise those of the serial run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/strip.hpp"

namespace pdp {

struct Body;

namespace comm {

bool built();  // compiled with MPI (PDP_MPI)
// Starts MPI when this process was started by an MPI launcher (mpirun sets its environment);
// otherwise nothing, and the run is serial. Returns whether MPI was started.
bool init(int& argc, char**& argv);
void finalize();  // after init() returned true
int rank();       // 0 without MPI
int size();       // 1 without MPI
// Prints `message` on stderr and stops every rank (MPI_Abort): an exception on one rank then
// ends the run instead of leaving the others waiting in a collective.
[[noreturn]] void abort_all(const std::string& message, int code);
void barrier();
// Wall seconds this process spent in MPI's exchanges and reductions so far (waiting for slower
// ranks included): the communication share of a run. 0 on one rank.
double seconds();

namespace detail {  // the MPI side, called only with more than one rank
void exchange_halo(const Body& body, std::vector<double>& a, std::vector<double>& b);
void ordered_sums(const std::vector<double>& items, int width, double* totals);
std::int64_t sum(std::int64_t v);
double min(double v);
bool any(bool v);
std::vector<double> gather(const std::vector<double>& mine);
void scatter(const std::vector<double>& all, std::vector<double>& mine);
std::int64_t offset(std::int64_t count);
}  // namespace detail

// Fills the halo rows of a and b (per-cell arrays of a strip) from the neighbouring strips.
void exchange_halo(const Body& body, std::vector<double>& a, std::vector<double>& b);

// totals[c] = sum over items (whole-body order) of items[item * width + c], added in item
// order; `items` holds this rank's items, in order.
inline void ordered_sums(const Strip& s, const std::vector<double>& items, int width,
                         double* totals) {
  if (s.split()) return detail::ordered_sums(items, width, totals);
  for (int c = 0; c < width; ++c) totals[c] = 0.0;
  for (std::size_t i = 0; i < items.size(); i += std::size_t(width))
    for (int c = 0; c < width; ++c) totals[c] += items[i + std::size_t(c)];
}
// Totals of per-block partial sums (adr.cpp, quasistatic.cpp): one block per lattice row of
// the uniform grid (blocks of points of a mesh), `columns` the partials of each sum. A strip
// contributes its owned rows; the padding's blocks are 0, so skipping them changes nothing.
void block_sums(const Body& body, const std::vector<const std::vector<double>*>& columns,
                double* totals);

inline std::int64_t sum(const Strip& s, std::int64_t v) { return s.split() ? detail::sum(v) : v; }
inline double min(const Strip& s, double v) { return s.split() ? detail::min(v) : v; }
// True on every rank when it is true on one: decisions taken from the clock or a signal.
inline bool any(const Strip& s, bool v) { return s.split() ? detail::any(v) : v; }

// Vectors split over the ranks in rank order (items of the owned rows, whole-body order), for
// work done on rank 0 alone (the Newton preconditioner's factor, solvers/newton_krylov.cpp).
// gather: rank 0 gets every rank's `mine`, concatenated in rank order; the others get nothing.
inline std::vector<double> gather(const Strip& s, const std::vector<double>& mine) {
  return s.split() ? detail::gather(mine) : mine;
}
// scatter: the inverse, each rank's `mine` (sized by it) filled from rank 0's `all`.
inline void scatter(const Strip& s, const std::vector<double>& all, std::vector<double>& mine) {
  if (s.split()) return detail::scatter(all, mine);
  mine = all;
}
// The sum of `count` over the lower ranks: where this rank's items start in the whole order.
inline std::int64_t offset(const Strip& s, std::int64_t count) {
  return s.split() ? detail::offset(count) : 0;
}

}  // namespace comm
}  // namespace pdp
