// Every bond law in float (solver.precision = "fp32") against the same law in double, along a
// loading path that enters every piece, unloads and reloads in both signs and breaks: the law
// value types must carry the same physics in either arithmetic. Stretches are floats, so both
// laws see the same s; the float law differs by its constants' and operations' rounding only.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "materials/pmb.hpp"
#include "materials/rock.hpp"
#include "rock_params.hpp"

namespace pdp {
namespace {

// Stretches in units of the envelope: out to 1.2 st and back, then to 1.2 sc and back (a bond
// broken on the way stays broken).
std::vector<float> path(double st, double sc) {
  std::vector<float> s;
  for (double f : {0.0, 0.3, 0.9, 1.1, 2.0, 1.0, 0.5, 3.0, 0.2, 5.0, 6.9, 4.0, 7.1, 2.0, 0.0})
    s.push_back(float(f / 7.0 * st));
  for (double f : {-0.3, -0.9, -1.1, -2.0, -1.0, -3.0, -0.5, -6.0, -7.2, -1.0})
    s.push_back(float(f / 7.0 * -sc));
  return s;
}

// Walks one bond of each arithmetic along `s`: g/c, the tangent, breakage, damage and work of
// the float law within a few float roundings (relative to the envelope's scale, st) of the
// double law's, both histories updated as the force loop does.
template <class Law64, class Law32>
void expect_same_law(const Law64& law64, const Law32& law32, const std::vector<float>& s,
                     double scale) {
  static_assert(std::is_same_v<typename Law32::Real, float>);
  typename Law64::History h64{};
  typename Law32::History h32{};
  int broken = 0;
  for (float sf : s) {
    const double g64 = law64.g_over_c(double(sf), h64);
    const float g32 = law32.g_over_c(sf, h32);
    const bool b64 = law64.breaks(double(sf), h64), b32 = law32.breaks(sf, h32);
    EXPECT_EQ(b64, b32) << "s = " << sf;
    broken += b64;
    const double tol = 4e-7 * scale;  // a few float roundings of g/c ~ st
    EXPECT_NEAR(double(g32), g64, tol) << "s = " << sf;
    EXPECT_NEAR(double(law32.slope_over_c(sf, h32)), law64.slope_over_c(double(sf), h64), 1e-5)
        << "s = " << sf;
    EXPECT_NEAR(double(law32.damage(sf, h32)), law64.damage(double(sf), h64), 1e-5) << "s = " << sf;
    const double w64 = law64.work_over_c(double(sf), h64);
    EXPECT_NEAR(double(law32.work_over_c(sf, h32)), w64,
                1e-6 * std::abs(w64) + 1e-9 * scale * scale)
        << "s = " << sf;
  }
  EXPECT_GT(broken, 0);  // the path broke the bond
}

class FloatLaws : public ::testing::TestWithParam<test::RockParams> {};

TEST_P(FloatLaws, EveryRockLawInFloatIsTheDoubleLaw) {
  const MaterialSpec m = GetParam().spec();
  const RockEnvelope env(m);
  const auto s = path(env.st, env.sc);
  const double scale = env.st;
  expect_same_law(RockElasticLaw(m), BasicRockElasticLaw<float>(m), s, scale);
  expect_same_law(RockIrreversibleLaw<HistoryPrecision::Q16>(m),
                  RockIrreversibleLaw<HistoryPrecision::Q16, float>(m), s, scale);
  expect_same_law(RockIrreversibleLaw<HistoryPrecision::Fp32>(m),
                  RockIrreversibleLaw<HistoryPrecision::Fp32, float>(m), s, scale);
  expect_same_law(RockIrreversibleLaw<HistoryPrecision::Fp64>(m),
                  RockIrreversibleLaw<HistoryPrecision::Fp64, float>(m), s, scale);
}
INSTANTIATE_TEST_SUITE_P(Params, FloatLaws,
                         ::testing::Values(test::kPaper41, test::kPaper43, test::kAsymmetric),
                         [](const auto& info) { return info.param.name; });

TEST(FloatLaws, PmbInFloatIsTheDoubleLaw) {
  const double s0 = 1e-3;
  std::vector<float> s;
  for (double f : {-2.0, -0.5, 0.0, 0.3, 0.999, 1.001, 2.0}) s.push_back(float(f * s0));
  expect_same_law(PmbLaw{s0}, BasicPmbLaw<float>{float(s0)}, s, s0);
}

}  // namespace
}  // namespace pdp
