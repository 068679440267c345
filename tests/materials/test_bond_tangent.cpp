// The contract every bond law keeps for the Newton iteration: slope_over_c is the derivative
// of g_over_c with the history frozen, on each side of the history's extreme, checked against
// central differences of g_over_c itself (away from the kinks between pieces).
#include <gtest/gtest.h>

#include <vector>

#include "materials/pmb.hpp"
#include "materials/rock.hpp"
#include "rock_params.hpp"

namespace pdp {
namespace {

// d(g/c)/ds by central differences with the history frozen (a copy takes each update).
template <class Law>
double numeric_slope(const Law& law, double s, const typename Law::History& h) {
  const double e = 1e-7 * std::max(std::abs(s), 1e-4);
  typename Law::History a = h, b = h;
  return (law.g_over_c(s + e, a) - law.g_over_c(s - e, b)) / (2 * e);
}

// Stretches across every piece of a rock envelope, off its breakpoints.
std::vector<double> rock_stretches(const RockEnvelope& env) {
  std::vector<double> s;
  for (double f : {0.3, 0.9, 1.1, 1.5, 1.9})
    for (double base : {env.s1t, env.s1c}) s.push_back(f * base);
  for (double f : {0.2, 0.5, 0.8}) {
    s.push_back(env.s2t + f * (env.st - env.s2t));
    s.push_back(env.s2c + f * (env.sc - env.s2c));
  }
  s.push_back(1.2 * env.st);  // broken: no force, no slope
  s.push_back(1.2 * env.sc);
  return s;
}

class BondTangent : public ::testing::TestWithParam<test::RockParams> {};

TEST_P(BondTangent, RockElasticSlopeIsTheEnvelopesDerivative) {
  const RockElasticLaw law(GetParam().spec());
  for (double s : rock_stretches(law.env)) {
    if (std::abs(s - law.env.s2t) < 1e-3 * law.env.s2t) continue;
    const double expected = law.env.beyond(s) ? 0.0 : numeric_slope(law, s, {});
    EXPECT_NEAR(law.slope_over_c(s, {}), expected, 1e-6 * std::max(1.0, std::abs(expected)))
        << "s = " << s;
  }
}

TEST_P(BondTangent, RockIrreversibleSlopeFollowsEnvelopeOrSecant) {
  const RockIrreversibleLaw<> law(GetParam().spec());
  const RockEnvelope& env = law.env;
  // A bond damaged in tension to s_h = 1.5 s1t and in compression to 1.5 s1c.
  RockIrreversibleLaw<>::History h;
  law.g_over_c(1.5 * env.s1t, h);
  law.g_over_c(1.5 * env.s1c, h);
  int secant = 0, envelope = 0;
  for (double s : rock_stretches(env)) {
    const double slope = law.slope_over_c(s, h);
    if (law.breaks(s, h)) {
      EXPECT_EQ(slope, 0.0) << "s = " << s;
      continue;
    }
    const double smax = law.s_max(h), smin = law.s_min(h);
    const bool inside = s >= 0 ? s < smax : s > smin;
    // Differences across the kink at the extreme itself average two slopes: checked below.
    if (std::abs(s - (s >= 0 ? smax : smin)) < 1e-3 * std::abs(s)) continue;
    // Inside the extremes the bond unloads along its secant; there g/c = s (1 - alpha(s_h)).
    EXPECT_NEAR(slope, numeric_slope(law, s, h), 1e-6 * std::max(1.0, std::abs(slope)))
        << "s = " << s;
    if (inside) {
      EXPECT_DOUBLE_EQ(slope, env.secant(s >= 0 ? smax : smin));
      ++secant;
    } else {
      EXPECT_DOUBLE_EQ(slope, env.slope_over_c(s));
      ++envelope;
    }
  }
  EXPECT_GT(secant, 3);  // both branches were checked
  EXPECT_GT(envelope, 3);
  // At the extreme itself the loading side is taken: the envelope's slope.
  EXPECT_DOUBLE_EQ(law.slope_over_c(law.s_max(h), h), env.slope_over_c(law.s_max(h)));
}

INSTANTIATE_TEST_SUITE_P(Params, BondTangent,
                         ::testing::Values(test::kPaper41, test::kPaper43, test::kAsymmetric),
                         ::testing::PrintToStringParamName());

TEST(BondTangent, PmbSlopeIsOne) {
  const PmbLaw law{1e-3};
  for (double s : {-2e-3, -1e-4, 0.0, 5e-4, 9e-4})
    EXPECT_NEAR(law.slope_over_c(s, {}), numeric_slope(law, s, {}), 1e-9);
}

}  // namespace
}  // namespace pdp
