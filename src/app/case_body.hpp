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

}  // namespace pdp::app
