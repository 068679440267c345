// The error measures of `pdpipe accuracy` on synthetic curves and fields with hand-computed values.
#include "pipeline/accuracy_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace pdp::pipeline;

TEST(CurveL2Error, ConstantOffsetOverALine) {
  // ref: s = e on [0, 1]; curve: s = e + 0.1, given at other strains (linear: interpolation is
  // exact). Relative L2 = sqrt(int 0.01 / int e^2) = sqrt(0.03), integrated exactly.
  const Curve ref{{0.0, 0.5, 1.0}, {0.0, 0.5, 1.0}};
  const Curve curve{{0.0, 0.3, 1.2}, {0.1, 0.4, 1.3}};
  const auto e = curve_l2_error(curve, ref, 1.0);
  ASSERT_TRUE(e.has_value());
  EXPECT_NEAR(*e, std::sqrt(0.03), 1e-12);
}

TEST(CurveL2Error, ComparesOnlyUpToTheEndStrain) {
  // Beyond e = 1 the curves part (a softening branch that differs); up to 1 they agree.
  const Curve ref{{0.0, 1.0, 2.0}, {0.0, 2.0, 0.0}};
  const Curve curve{{0.0, 1.0, 2.0}, {0.0, 2.0, 1.5}};
  EXPECT_DOUBLE_EQ(*curve_l2_error(curve, ref, 1.0), 0.0);
  // Up to 2: the difference rises linearly 0 -> 1.5 over [1, 2]; ref is a triangle of height 2.
  // Continuum: int (1.5 t)^2 dt = 0.75 over [0, 1]; int ref^2 = 2 * 4/3 = 8/3 -> sqrt(0.28125).
  EXPECT_NEAR(*curve_l2_error(curve, ref, 2.0), std::sqrt(0.75 / (8.0 / 3.0)), 1e-12);
}

TEST(CurveL2Error, ADropBetweenGridPointsCounts) {
  // A quasi-static reference that fails in a jump: s = e up to e = 1, then 0 one tiny increment
  // later; the curve drops the same way at 1.0001. They differ by s = e over [1, 1.0001]
  // (plus the two ramps 1e-9 wide, under 1e-9 of the integral): relative L2 =
  // sqrt(int_1^1.0001 e^2 / int_0^1 e^2) = sqrt(1.0001^3 - 1) = 0.017321. On 2001 equal samples
  // up to 1.2 (spacing 6e-4) no sample fell in [1, 1.0001] and the error read 0.
  const double w = 1e-9;
  const Curve ref{{0.0, 1.0, 1.0 + w, 1.2}, {0.0, 1.0, 0.0, 0.0}};
  const Curve curve{{0.0, 1.0001, 1.0001 + w, 1.2}, {0.0, 1.0001, 0.0, 0.0}};
  const double exact = std::sqrt(std::pow(1.0001, 3) - 1);
  EXPECT_NEAR(*curve_l2_error(curve, ref, 1.2), exact, 1e-5 * exact);
  // Swapped, the norm is the curve's, int_0^1.0001 e^2.
  EXPECT_NEAR(*curve_l2_error(ref, curve, 1.2), exact / std::pow(1.0001, 1.5), 1e-5 * exact);
}

TEST(CurveL2Error, RowsAtOneStrainAreAVerticalDrop) {
  // The drop of ref at e = 1 given as two rows at the same strain: identical to itself, and
  // against a curve that stays at s = 1 past it the difference is 1 over [1, 1.2]:
  // sqrt(0.2 / (1/3)) exactly.
  const Curve ref{{0.0, 1.0, 1.0, 1.2}, {0.0, 1.0, 0.0, 0.0}};
  EXPECT_DOUBLE_EQ(*curve_l2_error(ref, ref, 1.2), 0.0);
  const Curve flat{{0.0, 1.0, 1.2}, {0.0, 1.0, 1.0}};
  EXPECT_NEAR(*curve_l2_error(flat, ref, 1.2), std::sqrt(0.6), 1e-12);
}

TEST(CurveL2Error, ACurveThatEndsEarlyIsNotCompared) {
  const Curve ref{{0.0, 1.0}, {0.0, 1.0}};
  const Curve shorter{{0.0, 0.8}, {0.0, 0.8}};
  EXPECT_FALSE(curve_l2_error(shorter, ref, 0.9).has_value());
  EXPECT_FALSE(curve_l2_error(ref, shorter, 0.9).has_value());
  EXPECT_TRUE(curve_l2_error(shorter, ref, 0.8).has_value());
}

TEST(DamageShare, CountsPointsThatDifferByMoreThanHalf) {
  // Differences 0, 0.7, 0.6, 0, 0.5 (exactly the threshold: not counted) -> 2 of 5.
  EXPECT_DOUBLE_EQ(*damage_share({0, 0.2, 1, 1, 0.5}, {0, 0.9, 0.4, 1, 0.0}), 0.4);
  EXPECT_DOUBLE_EQ(*damage_share({0.3, 0.3}, {0.3, 0.3}), 0.0);
}

TEST(DamageShare, DifferentGridsAreNotCompared) {
  EXPECT_FALSE(damage_share({0, 1, 1}, {0, 1}).has_value());
}

TEST(RelativeError, OfAValueAgainstItsReference) {
  EXPECT_DOUBLE_EQ(relative_error(90, 100), 0.1);
  EXPECT_DOUBLE_EQ(relative_error(-110, -100), 0.1);
  EXPECT_DOUBLE_EQ(relative_error(0.5, 0), 0.5);
}
