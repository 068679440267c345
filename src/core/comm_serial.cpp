// The communicator without MPI (PDP_MPI off): one rank, and the collectives are never called.
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "core/comm.hpp"

namespace pdp::comm {

bool built() { return false; }
bool init(int&, char**&) { return false; }
void finalize() {}
int rank() { return 0; }
int size() { return 1; }
void abort_all(const std::string& message, int code) {
  std::fprintf(stderr, "%s\n", message.c_str());
  std::exit(code);
}
void barrier() {}
double seconds() { return 0.0; }

namespace detail {
namespace {
[[noreturn]] void no_mpi() { throw std::logic_error("a strip of several ranks without MPI"); }
}  // namespace
void exchange_halo(const Body&, std::vector<double>&, std::vector<double>&) { no_mpi(); }
void ordered_sums(const std::vector<double>&, int, double*) { no_mpi(); }
std::int64_t sum(std::int64_t) { no_mpi(); }
double min(double) { no_mpi(); }
bool any(bool) { no_mpi(); }
std::vector<double> gather(const std::vector<double>&) { no_mpi(); }
void scatter(const std::vector<double>&, std::vector<double>&) { no_mpi(); }
std::int64_t offset(std::int64_t) { no_mpi(); }
}  // namespace detail

}  // namespace pdp::comm
