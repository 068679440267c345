// Domain decomposition of the uniform lattice into strips of rows, one per MPI rank
// (docs/mpi.md). A rank's Body is its strip: the rows it owns plus, above and below, a halo as
// deep as the lattice's padding (the stencil's reach, one horizon: pad = reach cells), so
// that the force loop, which walks the rows inside the padding, computes exactly the owned
// rows and reads the halo for their neighbours. Every value (positions, volumes,
// surface-corrected coefficients, flaw cuts) is cut from the whole body or from a window of it
// built around the strip (model/build_body.hpp's build_strip), so a strip holds bitwise the
// numbers the serial body holds there.
#pragma once

#include <cstdint>
#include <vector>

namespace pdp {

struct Body;
struct Lattice;

struct Strip {
  int rank = 0, ranks = 1;
  int row0 = 0;        // the whole lattice's row of this body's row 0
  int whole_rows = 0;  // the whole lattice's ny (0: this body is the whole body)
  int halo = 0;        // rows exchanged on each side (= lattice.pad)
  bool split() const { return ranks > 1; }
};

// The first owned row of every rank and, last, the end of the interior: ranks + 1 rows of the
// whole lattice, splitting its interior rows [pad, ny - pad) as evenly as whole rows allow.
std::vector<int> strip_bounds(int ny, int pad, int ranks);

// Throws std::runtime_error for a mesh body (grid.kind = "mesh"), which stays on one rank: a
// run refuses it before building anything.
void require_uniform_grid(bool mesh);

// Rank `rank`'s strip of a whole uniform-grid body cut into `ranks`. Throws std::runtime_error
// for a mesh body and when a strip would own fewer rows than its halo (each halo then comes
// from the neighbouring strip alone). `prebroken` stays the whole body's count.
Body cut_strip(const Body& whole, int rank, int ranks);
// The same strip cut from a body that holds only rows [base, base + its ny) of the whole
// lattice W (model/build_body.hpp's build_strip builds such a window around a strip), which
// is consumed: each of its arrays is freed once copied.
Body cut_strip(Body&& window, const Lattice& W, int base, int rank, int ranks);

}  // namespace pdp
