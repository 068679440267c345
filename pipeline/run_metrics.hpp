// A run folder's frames, flaws and response as the input of the crack metrics
// (src/analysis/crack_metrics.hpp, docs/crack-metrics.md).
#pragma once

#include <filesystem>

#include "analysis/crack_metrics.hpp"

namespace pdp::pipeline {

// Every frame of rundir's series (the first must be step 0, the reference), its flaws.vtp and
// the peak |axial_stress_MPa| of response.csv. The horizon is the case's (m), which the frames
// do not carry. Throws std::runtime_error naming a missing or malformed file or field.
analysis::Input read_metrics_input(const std::filesystem::path& rundir, double horizon);

}  // namespace pdp::pipeline
