// The per-step response table (response.csv) and the run summary (summary.json).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "solvers/run.hpp"

namespace pdp {

// Columns: step,time,axial_strain,axial_stress_MPa,broken_bonds,damping,residual,iterations.
std::string response_csv(const std::vector<StepRecord>& rows);
// Reads a response.csv written by response_csv, keeping rows up to `last_step`.
std::vector<StepRecord> read_response_csv(const std::filesystem::path& file, int last_step);

struct Peak {
  double stress_MPa = 0, strain = 0;
  int step = 0;
};
// The peak of the axial stress in the load's sense: the largest value (response.csv's sign,
// compression positive) for a compressive load, the most negative for a tensile one; the
// stress and strain keep response.csv's sign. 0 at step 0 when no row passes zero that way.
Peak find_peak(const std::vector<StepRecord>& rows, Sense sense);

}  // namespace pdp
