#include "solvers/increment_control.hpp"

#include <algorithm>
#include <cmath>

namespace pdp {

IncrementControl::IncrementControl(const Rules& rules) : rules_(rules) {
  s_.h = std::copysign(std::min(rules.max_increment, std::abs(rules.end)), rules.end);
}

bool IncrementControl::at_floor() const {
  return std::abs(0.5 * s_.h) < rules_.min_increment * (1 - 1e-12);
}

void IncrementControl::begin_increment() {
  const double left = rules_.end - s_.level;
  if (std::abs(s_.h) > std::abs(left)) s_.h = left;
}

bool IncrementControl::halve() {
  if (at_floor()) return false;
  s_.h *= 0.5;
  return true;
}

void IncrementControl::to_floor() {
  const double left = rules_.end - s_.level;
  s_.h = std::copysign(std::min(rules_.min_increment, std::abs(left)), left);
}

bool IncrementControl::relax_after_newton(int failures) const {
  return failures >= kNewtonFailures || at_floor();
}

bool IncrementControl::newton_stalled(double residual, double ratio, double tolerance,
                                      int steps_left) {
  return residual >= tolerance && residual < kStallBand * tolerance && ratio < 1 &&
         std::log(tolerance / residual) / std::log(ratio) > kStallMargin * steps_left;
}

double IncrementControl::slope_to(double stress) const {
  return (stress - s_.stress) / std::abs(s_.h);
}

IncrementControl::Verdict IncrementControl::judge(double stress, double would_break,
                                                  double intact) const {
  if (at_floor()) return Verdict::Accept;  // sudden failure at the floor
  if (would_break > rules_.max_broken_share * intact) return Verdict::TooManyBreaks;
  // Near a peak the slope of the response falls fast: an increment whose secant slope is
  // under half the last one's (a fall after a rise included) is halved, so the peak is
  // approached in increments down to min_increment instead of stepped over.
  if (rules_.displacement && s_.rising && slope_to(stress) < 0.5 * s_.slope)
    return Verdict::SlopeFalls;
  return Verdict::Accept;
}

void IncrementControl::accept(double stress, const Attempt& a) {
  // Easy: converged at the first try, quickly, breaking few bonds. Breaks alone do not hold
  // the increment: cracks growing stably break bonds in every increment, and holding
  // increments then kept flawed specimens near min_increment for the whole crack growth.
  const bool quick =
      a.adr ? a.iterations < rules_.max_iterations / 4 : a.iterations <= kQuickNewtonSteps;
  const bool easy = a.cuts == 0 && a.relaxed == 0 && quick &&
                    double(a.broken) <= kGrowShare * rules_.max_broken_share * double(a.intact);
  const double slope = slope_to(stress);
  s_.rising = slope > 0;
  s_.slope = slope;
  s_.stress = stress;
  s_.level += s_.h;
  if (std::abs(rules_.end - s_.level) <= 1e-12 * std::abs(rules_.end)) s_.level = rules_.end;
  s_.last_h = s_.h;
  if (easy) s_.h = std::copysign(std::min(rules_.max_increment, 2.0 * std::abs(s_.h)), s_.h);
}

}  // namespace pdp
