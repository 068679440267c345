// Errors of one run's answers against a reference run's (`pdpipe accuracy`): pure functions on
// curves and fields, so they can be checked against hand-computed values.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

namespace pdp::pipeline {

// A stress-strain curve as response.csv holds it (strain non-decreasing under displacement
// loading; compression positive).
struct Curve {
  std::vector<double> strain, stress;
};

// Relative L2 error of `curve` against `ref` over strain in [0, strain_end], both read as
// piecewise linear between their rows: sqrt(int (s - s_ref)^2 / int s_ref^2), integrated
// exactly. Rows at one strain are a vertical drop. Empty when either curve ends before
// strain_end (it cannot be compared there).
std::optional<double> curve_l2_error(const Curve& curve, const Curve& ref, double strain_end);

// Share of points whose damage differs by more than `threshold` between two frames of the same
// points; empty when the point counts differ (different grids: no point-by-point comparison).
std::optional<double> damage_share(const std::vector<double>& damage,
                                   const std::vector<double>& ref, double threshold = 0.5);

// |value - ref| / |ref| (the absolute difference when ref is 0).
double relative_error(double value, double ref);

// A run folder's stress-strain curve (response.csv, the load state of step 0 first).
Curve read_curve(const std::filesystem::path& rundir);

// The damage of every point in the run's last frame (series.pvd), in the frame's point order.
std::vector<double> final_damage(const std::filesystem::path& rundir);

}  // namespace pdp::pipeline
