// The subcommands of the pdpipe CLI; each returns the process exit code.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/case.hpp"

namespace pdp::app {

struct RunArgs {
  std::string case_file;  // empty: the built-in default case
  std::filesystem::path out;
  std::vector<std::string> sets;  // --set KEY=VALUE overrides
  int threads = 0;
  bool quiet = false, force = false, resume = false, render = true, use_default = false;
  std::optional<double> checkpoint_minutes;  // --checkpoint-minutes; unset: the case's
};
int run_command(const RunArgs& args);

// Wall-clock minutes between checkpoints: --checkpoint-minutes when given, else case_minutes.
double checkpoint_minutes(const RunArgs& args, double case_minutes);

// Runs a loaded case into `dir` (which must be new or hold the checkpoint of args.resume).
struct RunResult {
  bool stopped = false;
  double peak_stress_MPa = 0, peak_strain = 0, wall_s = 0;
  std::int64_t points = 0, bonds = 0;
};
RunResult execute_run(Case kase, const std::filesystem::path& dir, const RunArgs& args);

// The convergence study of the paper's Figs. 9-10: the case at several horizons with m fixed
// and at several m with the horizon fixed; a table of peak stress, peak strain and wall time.
// An existing study folder of the same case is continued: finished variants are skipped.
struct StudyArgs {
  std::string case_file;
  std::filesystem::path out;
  int m = 4;                                        // m of the horizon series
  std::vector<double> horizons = {4e-3, 3e-3, 2e-3};  // m
  double horizon = 4e-3;                            // horizon of the m series, m
  std::vector<int> ms = {2, 3, 4};
  int threads = 0;
  bool force = false, resume = false;  // resume: fail unless there is a study to continue
};
int study_command(const StudyArgs& args);

struct BenchArgs {
  long points = 250000;
  int m = 4, steps = 100, threads = 0;
  MaterialModel model = MaterialModel::Pmb;  // rock: the elastic range, full arithmetic
};
int bench_command(const BenchArgs& args);

struct GeometryArgs {
  std::string case_file;
  std::filesystem::path out;
};
int geometry_command(const GeometryArgs& args);

struct BondlawArgs {
  std::string case_file;
  std::optional<double> from, to;
  int n = 401;
};
int bondlaw_command(const BondlawArgs& args);

}  // namespace pdp::app
