// The geometry and body of a loaded case, with geometry errors reported against the case file.
#pragma once

#include <functional>

#include "model/build_body.hpp"

namespace pdp::app {

struct CaseBody {
  CaseGeometry geometry;
  Body body;
};

// Throws CaseFileError naming the case file and the key when the geometry is invalid.
CaseBody build_case_body(const Case& kase);
// The same, calling check(geometry) before the body is built (the memory check of a run).
CaseBody build_case_body(const Case& kase, const std::function<void(const CaseGeometry&)>& check);
// Under MPI (every rank calls it): rank `rank`'s strip of the body split over `ranks`, built
// from a window of its rows (build_strip), or, where a window cannot give the whole body's
// values on some rank, cut from the whole body on every rank; `prebroken` is the whole body's.
CaseBody build_case_strip(const Case& kase, const std::function<void(const CaseGeometry&)>& check,
                          int rank, int ranks);

}  // namespace pdp::app
