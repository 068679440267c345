#include "materials/bondlaw_table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <stdexcept>

#include "core/errors.hpp"
#include "materials/rock.hpp"

namespace pdp {
namespace {

struct Row {
  double g, alpha, w;
};

// Eq. 7 as an envelope: g/c = s until s0, then broken; w is the work integral.
Row pmb_row(double s0, double s) {
  const bool broken = s > s0;
  return {broken ? 0.0 : s, broken ? 1.0 : 0.0, 0.5 * (broken ? s0 * s0 : s * s)};
}

}  // namespace

void write_bondlaw_csv(std::ostream& os, const MaterialSpec& m, double from, double to, int n) {
  if (n < 1) throw std::invalid_argument(fmt::format("bond-law table needs n >= 1, got {}", n));
  const bool rock = m.model == MaterialModel::Rock;
  // Built only for "rock", so a PMB material's rock parameters are never validated.
  std::optional<RockEnvelope> env;
  if (rock) env.emplace(m);
  os << "s,g_over_c,alpha,w_over_c\n";
  for (int i = 0; i < n; ++i) {
    const double s = n == 1 ? from : std::lerp(from, to, double(i) / (n - 1));  // exact ends
    const Row r = env ? Row{env->g_over_c(s), env->alpha(s), env->work_over_c(s)}
                      : pmb_row(m.s0, s);
    os << fmt::format("{:.10g},{:.10g},{:.10g},{:.10g}\n", s, r.g, r.alpha, r.w);
  }
}

std::pair<double, double> default_bondlaw_range(const MaterialSpec& m) {
  if (m.model == MaterialModel::Pmb) return {-2.0 * m.s0, 2.0 * m.s0};
  const RockEnvelope env(m);
  return {1.1 * env.sc, 1.1 * env.st};
}

}  // namespace pdp
