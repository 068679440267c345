// Run time against error (`pdpipe accuracy`): one labelled marker per setting, log axes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pdp::pipeline {

struct ParetoPoint {
  std::string label;
  double wall_s = 0, error = 0;
};

// Error against wall time, both axes logarithmic, each setting its own marker and legend entry.
// Points with an error or time not > 0 (the reference itself) cannot sit on log axes and are
// left out; throws when none is left.
void write_pareto_chart(const std::vector<ParetoPoint>& points, const std::string& title,
                        const std::string& error_title, int width,
                        const std::filesystem::path& png);

}  // namespace pdp::pipeline
