// The increment rules of the quasi-static solver (solvers/increment_control.hpp), on their
// own: no body, no cracking path, so every rule is exercised exactly.
#include <gtest/gtest.h>

#include <cmath>

#include "solvers/increment_control.hpp"

namespace pdp {
namespace {

using Verdict = IncrementControl::Verdict;

IncrementControl::Rules compression() {
  IncrementControl::Rules r;
  r.end = -1e-3;
  r.max_increment = 1e-4;
  r.min_increment = 1e-4 / 16;
  r.max_broken_share = 1e-3;
  r.max_iterations = 400;
  r.displacement = true;
  return r;
}

// Converged by Newton at the first try in `steps` steps, breaking `broken` of 1e6 bonds.
IncrementControl::Attempt newton(int steps = 1, std::int64_t broken = 0) {
  IncrementControl::Attempt a;
  a.iterations = steps;
  a.broken = broken;
  a.intact = 1000000;
  return a;
}

}  // namespace

TEST(IncrementControl, StartsAtMaxIncrementInTheLoadsSense) {
  const IncrementControl c(compression());
  EXPECT_EQ(c.h(), -1e-4);
  IncrementControl::Rules r = compression();
  r.end = -3e-5;  // less load than one increment
  EXPECT_EQ(IncrementControl(r).h(), -3e-5);
}

TEST(IncrementControl, GrowsAfterEasyIncrementsButNeverAboveMaxIncrement) {
  IncrementControl c(compression());
  ASSERT_TRUE(c.halve());
  ASSERT_TRUE(c.halve());
  EXPECT_EQ(c.h(), -2.5e-5);
  double stress = 0;
  c.begin_increment();
  c.accept(stress += 1, newton());
  EXPECT_EQ(c.h(), -5e-5);
  c.accept(stress += 2, newton(IncrementControl::kQuickNewtonSteps));  // still quick
  EXPECT_EQ(c.h(), -1e-4);
  c.accept(stress += 4, newton());
  EXPECT_EQ(c.h(), -1e-4);  // capped
  EXPECT_EQ(c.last_h(), -1e-4);
}

TEST(IncrementControl, HoldsAfterAnIncrementThatWasNotEasy) {
  const double share = compression().max_broken_share;
  const std::int64_t few = std::int64_t(IncrementControl::kGrowShare * share * 1e6);
  IncrementControl::Attempt cut = newton(), relaxed = newton(), slow = newton(6);
  IncrementControl::Attempt breaking = newton(1, few + 1), slow_adr = newton(100);
  cut.cuts = 1;
  relaxed.relaxed = 1;
  slow_adr.adr = true;  // a quarter of max_iterations = 400
  for (const auto& a : {cut, relaxed, slow, breaking, slow_adr}) {
    IncrementControl c(compression());
    ASSERT_TRUE(c.halve());
    c.accept(1.0, a);
    EXPECT_EQ(c.h(), -5e-5);
  }
  // Breaks within a quarter of the share do not hold it (cracks growing stably break bonds
  // in every increment), nor does an ADR attempt under a quarter of max_iterations.
  IncrementControl::Attempt quick_adr = newton(99, few);
  quick_adr.adr = true;
  for (const auto& a : {newton(1, few), quick_adr}) {
    IncrementControl c(compression());
    ASSERT_TRUE(c.halve());
    c.accept(1.0, a);
    EXPECT_EQ(c.h(), -1e-4);
  }
}

TEST(IncrementControl, CutsWhenTooManyBondsWouldBreakExceptAtTheFloor) {
  IncrementControl c(compression());
  EXPECT_EQ(c.judge(1.0, 1000, 1e6), Verdict::Accept);  // exactly the share
  EXPECT_EQ(c.judge(1.0, 1001, 1e6), Verdict::TooManyBreaks);
  while (c.halve()) {
  }
  EXPECT_EQ(c.judge(1.0, 5000, 1e6), Verdict::Accept);  // sudden failure at min_increment
}

TEST(IncrementControl, CutsWhenTheSlopeFallsUnderHalfAfterARise) {
  IncrementControl c(compression());
  EXPECT_EQ(c.judge(-1.0, 0, 1e6), Verdict::Accept);  // no rise yet
  c.accept(10.0, newton(10));                         // slope 10 / 1e-4, no growth
  EXPECT_EQ(c.judge(15.0, 0, 1e6), Verdict::Accept);  // slope exactly half the last
  EXPECT_EQ(c.judge(14.9, 0, 1e6), Verdict::SlopeFalls);
  EXPECT_EQ(c.judge(9.0, 0, 1e6), Verdict::SlopeFalls);  // a fall
  ASSERT_TRUE(c.halve());  // half the rise over half the increment: the same slope
  EXPECT_EQ(c.judge(12.5, 0, 1e6), Verdict::Accept);
  EXPECT_EQ(c.judge(12.4, 0, 1e6), Verdict::SlopeFalls);
  while (c.halve()) {
  }
  EXPECT_EQ(c.judge(9.0, 0, 1e6), Verdict::Accept);  // at the floor a fall is accepted
  IncrementControl::Rules t = compression();
  t.displacement = false;  // under traction the stress is the load: no slope rule
  IncrementControl traction(t);
  traction.accept(10.0, newton(10));
  EXPECT_EQ(traction.judge(10.0, 0, 1e6), Verdict::Accept);
}

TEST(IncrementControl, AFallResetsTheRise) {
  IncrementControl c(compression());
  c.accept(10.0, newton(10));
  while (c.halve()) {
  }
  c.accept(9.0, newton(10));  // a fall accepted at the floor
  IncrementControl::State& s = c.state();
  EXPECT_FALSE(s.rising);
  s.h = -1e-4;  // back to a large increment: a further fall is no longer a cut
  EXPECT_EQ(c.judge(8.0, 0, 1e6), Verdict::Accept);
}

TEST(IncrementControl, FailedNewtonIsHalvedThenHandedToAdrAndAtTheFloorAtOnce) {
  IncrementControl c(compression());
  EXPECT_FALSE(c.relax_after_newton(1));
  EXPECT_FALSE(c.relax_after_newton(IncrementControl::kNewtonFailures - 1));
  EXPECT_TRUE(c.relax_after_newton(IncrementControl::kNewtonFailures));
  while (c.halve()) {
  }
  EXPECT_TRUE(c.relax_after_newton(1));
}

TEST(IncrementControl, HalvesDownToMinIncrementThenReportsALimitPoint) {
  IncrementControl c(compression());
  int halvings = 0;
  while (c.halve()) ++halvings;
  EXPECT_EQ(halvings, 4);  // 1e-4 / 16
  EXPECT_EQ(c.h(), -1e-4 / 16);
  EXPECT_TRUE(c.at_floor());
  EXPECT_FALSE(c.halve());  // a limit point: the increment stays at the floor
  EXPECT_EQ(c.h(), -1e-4 / 16);
  EXPECT_EQ(c.level(), 0.0);  // nothing was committed
}

// Residuals of Newton steps from the coarse 4.1 specimen near its peak (tolerance 1e-3).
TEST(IncrementControl, NewtonStallsWhenItsRateCannotReachTheToleranceInTheStepsLeft) {
  const double tol = 1e-3;
  // Step 13: 1.55606e-3 -> 1.55401e-3, about 330 more steps at that rate, 17 left. (It went
  // on to fail at step 14, no descent.)
  EXPECT_TRUE(IncrementControl::newton_stalled(1.55401e-3, 1.55401 / 1.55606, tol, 17));
  EXPECT_FALSE(IncrementControl::newton_stalled(1.55401e-3, 1.55401 / 1.55606, tol, 170));
  // The small specimen of test_quasistatic.cpp (tolerance 1e-4), step 5: 1.6737e-4 ->
  // 1.6467e-4, about 31 more steps, 25 left: within the margin, and it did converge.
  EXPECT_FALSE(IncrementControl::newton_stalled(1.6467e-4, 1.6467 / 1.6737, 1e-4, 25));
  // Step 2: 1.45906e-3 -> 1.38694e-3, about 6 more steps at that rate (it converged at 3).
  EXPECT_FALSE(IncrementControl::newton_stalled(1.38694e-3, 1.38694 / 1.45906, tol, 28));
  // From rest (the first increment), 0.947 -> 0.903: slow, but far from the tolerance.
  EXPECT_FALSE(IncrementControl::newton_stalled(0.902753, 0.902753 / 0.947342, tol, 28));
  EXPECT_FALSE(IncrementControl::newton_stalled(0.99e-3, 0.999, tol, 0));  // converged
}

TEST(IncrementControl, LandsOnLoadingEndExactly) {
  IncrementControl::Rules r = compression();
  r.end = -2.97e-4;  // not a multiple of the increment, and not exact in binary
  r.max_increment = 1.32e-5;
  r.min_increment = 1.32e-5 / 256;
  IncrementControl c(r);
  int increments = 0;
  while (!c.finished()) {
    c.begin_increment();
    EXPECT_LE(std::abs(c.h()), r.max_increment);
    EXPECT_LE(std::abs(c.level() + c.h()), std::abs(r.end) * (1 + 1e-15));
    c.accept(double(increments), newton());
    ASSERT_LT(++increments, 100);
  }
  EXPECT_EQ(c.level(), r.end);
  EXPECT_EQ(increments, 23);  // 22 full increments and the 0.5 left
}

}  // namespace pdp

namespace pdp {

// A jump past a limit point takes min_increment in the load's sense, or what is left of the
// load when that is less.
TEST(IncrementControl, AJumpTakesMinIncrementOrWhatIsLeft) {
  IncrementControl c(compression());
  c.to_floor();
  EXPECT_EQ(c.h(), -1e-4 / 16);
  c.state().level = -1e-3 + 1e-6;
  c.to_floor();
  EXPECT_NEAR(c.h(), -1e-6, 1e-18);  // end - level, rounded
}

}  // namespace pdp
