#include "io/run_table.hpp"

#include <fstream>
#include <sstream>

#include <fmt/format.h>

namespace pdp {

std::string response_csv(const std::vector<StepRecord>& rows) {
  std::string s = "step,time,axial_strain,axial_stress_MPa,broken_bonds,damping,residual,iterations\n";
  for (const auto& r : rows)
    s += fmt::format("{},{:.10g},{:.10g},{:.10g},{},{:.6g},{:.6g},{}\n", r.step, r.time,
                     r.axial_strain, r.axial_stress * 1e-6, r.broken, r.damping, r.residual,
                     r.iterations);
  return s;
}

std::vector<StepRecord> read_response_csv(const std::filesystem::path& file, int last_step) {
  std::vector<StepRecord> rows;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    StepRecord r;
    double stress_MPa = 0;
    long long broken = 0;
    if (std::sscanf(line.c_str(), "%d,%lf,%lf,%lf,%lld,%lf,%lf,%d", &r.step, &r.time,
                    &r.axial_strain, &stress_MPa, &broken, &r.damping, &r.residual,
                    &r.iterations) != 8)
      break;
    r.axial_stress = stress_MPa * 1e6;
    r.broken = broken;
    if (r.step > last_step) break;
    rows.push_back(r);
  }
  return rows;
}

Peak find_peak(const std::vector<StepRecord>& rows, Sense sense) {
  const double sign = sense == Sense::Compression ? 1.0 : -1.0;
  Peak p;
  for (const auto& r : rows)
    if (sign * r.axial_stress * 1e-6 > sign * p.stress_MPa)
      p = {r.axial_stress * 1e-6, r.axial_strain, r.step};
  return p;
}

}  // namespace pdp
