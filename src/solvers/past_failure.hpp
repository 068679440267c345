// When a run has gone far past the specimen's failure: nothing after it is a measurement
// (pieces pulled apart by a traction, or a shattered specimen squeezed on), so `pdpipe run`
// ends it there rather than report absurd strains as a finished test.
#pragma once

#include <cmath>
#include <string>

#include <fmt/format.h>

#include "solvers/run.hpp"

namespace pdp {

// 5 % axial strain: several times the failure strain of any rock-like case (the paper's
// peaks are below 1 %), and where the small-stretch bond laws stop meaning anything.
constexpr double kPastFailureStrain = 0.05;

// Why the run should end at this row, or "" to go on.
inline std::string past_failure(const StepRecord& r) {
  if (std::abs(r.axial_strain) <= kPastFailureStrain) return "";
  return fmt::format(
      "the axial strain {:.3g} at step {} is beyond {:g}: the specimen has failed "
      "and the load runs on past it",
      r.axial_strain, r.step, kPastFailureStrain);
}

}  // namespace pdp
