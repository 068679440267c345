#include "pipeline/accuracy_metrics.hpp"

#include <vtkDataArray.h>
#include <vtkPointData.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <stdexcept>

#include "pipeline/run_folder.hpp"

namespace pdp::pipeline {

namespace {

// Linear interpolation of (x, y) at x = at, x non-decreasing and at within [x.front(), x.back()].
double interpolate(const std::vector<double>& x, const std::vector<double>& y, double at) {
  const auto hi = std::upper_bound(x.begin(), x.end(), at);
  if (hi == x.end()) return y.back();
  if (hi == x.begin()) return y.front();
  const std::size_t j = std::size_t(hi - x.begin()), i = j - 1;
  const double w = x[j] > x[i] ? (at - x[i]) / (x[j] - x[i]) : 0.0;
  return y[i] + w * (y[j] - y[i]);
}

}  // namespace

std::optional<double> curve_l2_error(const Curve& curve, const Curve& ref, double strain_end,
                                     int samples) {
  for (const Curve* c : {&curve, &ref})
    if (c->strain.empty() || c->strain.back() < strain_end * (1 - 1e-12) || c->strain.front() > 0.0)
      return std::nullopt;
  double diff = 0, norm = 0;
  for (int k = 0; k < samples; ++k) {
    const double e = strain_end * k / (samples - 1);
    const double s = interpolate(curve.strain, curve.stress, e);
    const double r = interpolate(ref.strain, ref.stress, e);
    diff += (s - r) * (s - r);
    norm += r * r;
  }
  return norm > 0 ? std::sqrt(diff / norm) : std::sqrt(diff);
}

std::optional<double> damage_share(const std::vector<double>& damage,
                                   const std::vector<double>& ref, double threshold) {
  if (damage.size() != ref.size() || ref.empty()) return std::nullopt;
  std::size_t differ = 0;
  for (std::size_t i = 0; i < ref.size(); ++i) differ += std::fabs(damage[i] - ref[i]) > threshold;
  return double(differ) / double(ref.size());
}

double relative_error(double value, double ref) {
  return ref != 0 ? std::fabs(value - ref) / std::fabs(ref) : std::fabs(value - ref);
}

Curve read_curve(const std::filesystem::path& rundir) {
  const Table t = read_response(rundir);
  Curve c{t.column("axial_strain"), t.column("axial_stress_MPa")};
  // response.csv starts at step 1; the unloaded state is the origin of every curve.
  c.strain.insert(c.strain.begin(), 0.0);
  c.stress.insert(c.stress.begin(), 0.0);
  return c;
}

std::vector<double> final_damage(const std::filesystem::path& rundir) {
  const auto series = read_series(rundir);  // throws when it lists no frames
  const auto frame = read_frame(series.back().file);
  vtkDataArray* d = frame->GetPointData()->GetArray("damage");
  if (!d) throw std::runtime_error(series.back().file.string() + ": no damage field");
  std::vector<double> v(std::size_t(d->GetNumberOfTuples()));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = d->GetComponent(vtkIdType(i), 0);
  return v;
}

}  // namespace pdp::pipeline
