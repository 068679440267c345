// The communicator with MPI (PDP_MPI on): MPI_COMM_WORLD, one strip per rank in rank order.
#include <mpi.h>

#include <cstdio>
#include <cstdlib>

#include "core/body.hpp"
#include "core/comm.hpp"

namespace pdp::comm {

namespace {
// The clock of seconds(): as process-wide as MPI_COMM_WORLD, which it times; only the main
// thread calls MPI (MPI_THREAD_FUNNELED), so it needs no lock.
double g_seconds = 0;

// Adds the wall time of its scope to g_seconds.
struct Clocked {
  double t0 = MPI_Wtime();
  ~Clocked() { g_seconds += MPI_Wtime() - t0; }
};

bool started() {
  int on = 0, off = 0;
  MPI_Initialized(&on);
  if (on) MPI_Finalized(&off);
  return on && !off;
}
}  // namespace

bool built() { return true; }

bool init(int& argc, char**& argv) {
  // Open MPI's and PMIx's launchers set these; without them the process runs alone, and
  // MPI is not started (a singleton MPI_Init costs time and may look for a daemon).
  if (!std::getenv("OMPI_COMM_WORLD_SIZE") && !std::getenv("PMIX_RANK") && !std::getenv("PMI_SIZE"))
    return false;
  int provided = 0;
  // OpenMP threads compute, only the main thread calls MPI.
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  return true;
}

void finalize() {
  if (started()) MPI_Finalize();
}

int rank() {
  if (!started()) return 0;
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

int size() {
  if (!started()) return 1;
  int s = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &s);
  return s;
}

void abort_all(const std::string& message, int code) {
  std::fprintf(stderr, "%s\n", message.c_str());
  std::fflush(stderr);
  if (started() && size() > 1) MPI_Abort(MPI_COMM_WORLD, code);
  finalize();
  std::exit(code);
}

void barrier() {
  if (started()) MPI_Barrier(MPI_COMM_WORLD);
}

double seconds() { return g_seconds; }

namespace detail {

void exchange_halo(const Body& body, std::vector<double>& a, std::vector<double>& b) {
  const Clocked clock;
  const Strip& s = body.strip;
  const int pad = body.lattice.pad, ny = body.lattice.ny;
  const int count = pad * body.lattice.nx;
  auto row = [&](std::vector<double>& v, int r) {
    return v.data() + std::int64_t(r) * body.lattice.nx;
  };
  MPI_Request req[8];
  int n = 0;
  std::vector<double>* arrays[2] = {&a, &b};
  for (int t = 0; t < 2; ++t) {
    std::vector<double>& v = *arrays[t];
    if (s.rank > 0) {  // the strip below: its top owned rows are our lower halo
      MPI_Irecv(row(v, 0), count, MPI_DOUBLE, s.rank - 1, t, MPI_COMM_WORLD, &req[n++]);
      MPI_Isend(row(v, pad), count, MPI_DOUBLE, s.rank - 1, t, MPI_COMM_WORLD, &req[n++]);
    }
    if (s.rank + 1 < s.ranks) {
      MPI_Irecv(row(v, ny - pad), count, MPI_DOUBLE, s.rank + 1, t, MPI_COMM_WORLD, &req[n++]);
      MPI_Isend(row(v, ny - 2 * pad), count, MPI_DOUBLE, s.rank + 1, t, MPI_COMM_WORLD, &req[n++]);
    }
  }
  MPI_Waitall(n, req, MPI_STATUSES_IGNORE);
}

void ordered_sums(const std::vector<double>& items, int width, double* totals) {
  const Clocked clock;
  int ranks = 1, me = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  const int mine = int(items.size());
  std::vector<int> counts(me == 0 ? ranks : 0), displs(me == 0 ? ranks : 0);
  MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<double> all;
  if (me == 0) {
    int total = 0;
    for (int r = 0; r < ranks; ++r) displs[r] = total, total += counts[r];
    all.resize(std::size_t(total));
  }
  MPI_Gatherv(items.data(), mine, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE,
              0, MPI_COMM_WORLD);
  if (me == 0) {  // the serial loop's order: item by item, from 0
    for (int c = 0; c < width; ++c) totals[c] = 0.0;
    for (std::size_t i = 0; i < all.size(); i += std::size_t(width))
      for (int c = 0; c < width; ++c) totals[c] += all[i + std::size_t(c)];
  }
  MPI_Bcast(totals, width, MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

std::int64_t sum(std::int64_t v) {
  const Clocked clock;
  std::int64_t t = 0;  // integers: exact in any order
  MPI_Allreduce(&v, &t, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  return t;
}

double min(double v) {
  const Clocked clock;
  double t = 0;  // the minimum is exact in any order
  MPI_Allreduce(&v, &t, 1, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
  return t;
}

bool any(bool v) {
  const Clocked clock;
  int in = v ? 1 : 0, out = 0;
  MPI_Allreduce(&in, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out != 0;
}

namespace {
// The item counts of every rank and where each starts, on rank 0 (empty elsewhere).
void layout(int mine, std::vector<int>& counts, std::vector<int>& displs) {
  int ranks = 1, me = 0;
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  counts.assign(me == 0 ? ranks : 0, 0);
  displs.assign(me == 0 ? ranks : 0, 0);
  MPI_Gather(&mine, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  for (std::size_t r = 1; r < counts.size(); ++r) displs[r] = displs[r - 1] + counts[r - 1];
}
}  // namespace

std::vector<double> gather(const std::vector<double>& mine) {
  const Clocked clock;
  std::vector<int> counts, displs;
  layout(int(mine.size()), counts, displs);
  std::vector<double> all(counts.empty() ? 0 : std::size_t(displs.back() + counts.back()));
  MPI_Gatherv(mine.data(), int(mine.size()), MPI_DOUBLE, all.data(), counts.data(), displs.data(),
              MPI_DOUBLE, 0, MPI_COMM_WORLD);
  return all;
}

void scatter(const std::vector<double>& all, std::vector<double>& mine) {
  const Clocked clock;
  std::vector<int> counts, displs;
  layout(int(mine.size()), counts, displs);
  MPI_Scatterv(all.data(), counts.data(), displs.data(), MPI_DOUBLE, mine.data(), int(mine.size()),
               MPI_DOUBLE, 0, MPI_COMM_WORLD);
}

std::int64_t offset(std::int64_t count) {
  const Clocked clock;
  std::int64_t below = 0;  // MPI_Exscan leaves rank 0's undefined
  MPI_Exscan(&count, &below, 1, MPI_INT64_T, MPI_SUM, MPI_COMM_WORLD);
  int me = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &me);
  return me == 0 ? 0 : below;
}

}  // namespace detail

}  // namespace pdp::comm
