// The two rock bond laws (docs/model.md §3.2): the literal elastic reading and the irreversible
// default with separate tensile and compressive envelopes, driven one bond at a time.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "materials/rock.hpp"
#include "q16_reference_law.hpp"
#include "rock_params.hpp"

namespace pdp {
namespace {

using test::RockParams;

// n + 1 evenly spaced stretches from a to b inclusive.
std::vector<double> path(double a, double b, int n) {
  std::vector<double> s(n + 1);
  for (int i = 0; i <= n; ++i) s[i] = a + (b - a) * i / n;
  return s;
}

class RockLawTest : public ::testing::TestWithParam<RockParams> {
 protected:
  RockIrreversibleLaw<> irr{GetParam().spec()};
  RockElasticLaw ela{GetParam().spec()};
  const RockEnvelope& env = irr.env;
  // A stretch in tensile softening and one in compressive hardening.
  double sa_t() const { return 0.5 * (env.s2t + env.st); }
  double sa_c() const { return 0.5 * (env.s1c + env.s2c); }
};

TEST_P(RockLawTest, IrreversibleLoadsAlongTheEnvelope) {
  RockIrreversibleLaw<>::History h;
  for (const double s : path(0.0, sa_t(), 200)) {
    EXPECT_NEAR(irr.g_over_c(s, h), env.g_over_c(s), 1e-14 * env.s2t) << s;
    EXPECT_FALSE(irr.breaks(s, h));
    EXPECT_NEAR(irr.damage(s, h), env.alpha(s), 1e-14) << s;
    EXPECT_LE(irr.s_max(h), s);  // the storage never overstates the extreme
    // and is within one code (and its guard) of it past the linear band (0 inside it)
    EXPECT_GE(irr.s_max(h), s <= env.s1t ? 0.0 : s - 1.07 * irr.store.dt);
    EXPECT_NEAR(irr.work_over_c(s, h), env.work_over_c(s), 1e-12 * env.work_over_c(s)) << s;
  }
  EXPECT_EQ(irr.s_min(h), 0.0);
}

// Unloading to zero and reloading follows the secant through s_max, which stays below the
// envelope: damage never heals. Past s_max the bond rejoins the envelope.
TEST_P(RockLawTest, IrreversibleUnloadsAndReloadsAlongTheTensileSecant) {
  RockIrreversibleLaw<>::History h;
  for (const double s : path(0.0, sa_t(), 50)) irr.g_over_c(s, h);
  const double smax = irr.s_max(h);  // as stored
  const double a = env.alpha(smax);
  ASSERT_GT(a, 0.1);
  const auto down = path(smax, 0.0, 40), up = path(0.0, smax, 40);
  for (const auto* leg : {&down, &up}) {
    for (const double s : *leg) {
      const double g = irr.g_over_c(s, h);
      EXPECT_NEAR(g, s * (1.0 - a), 1e-14 * env.s2t) << s;  // Eq. 16 with alpha(s_max)
      if (s > 0.0 && s < smax) {
        EXPECT_LT(g, env.g_over_c(s)) << s;
      }
      EXPECT_NEAR(irr.damage(s, h), a, 1e-14) << s;
      EXPECT_FALSE(irr.breaks(s, h));
    }
  }
  EXPECT_EQ(irr.s_max(h), smax);
  for (const double s : path(sa_t(), env.st, 20)) {
    EXPECT_NEAR(irr.g_over_c(s, h), env.g_over_c(s), 1e-14 * env.s2t) << s;
  }
}

TEST_P(RockLawTest, TensileDamageDoesNotSoftenCompression) {
  RockIrreversibleLaw<>::History h;
  for (const double s : path(0.0, sa_t(), 50)) irr.g_over_c(s, h);
  const double at = env.alpha(irr.s_max(h));
  for (const double s : path(0.0, sa_c(), 50)) {
    EXPECT_NEAR(irr.g_over_c(s, h), env.g_over_c(s), -1e-14 * env.s2c) << s;
    EXPECT_NEAR(irr.damage(s, h), std::max(at, env.alpha(s)), 1e-14) << s;
  }
  // And the compressive excursion left the tensile secant as it was.
  const double s = 0.5 * env.s1t;
  EXPECT_NEAR(irr.g_over_c(s, h), s * (1.0 - at), 1e-14 * env.s2t);
}

TEST_P(RockLawTest, CompressiveDamageDoesNotSoftenTension) {
  RockIrreversibleLaw<>::History h;
  for (const double s : path(0.0, sa_c(), 50)) irr.g_over_c(s, h);
  const double ac = env.alpha(irr.s_min(h));
  ASSERT_GT(ac, 0.0);
  for (const double s : path(irr.s_min(h), 0.0, 20)) {
    EXPECT_NEAR(irr.g_over_c(s, h), s * (1.0 - ac), -1e-14 * env.s2c) << s;
  }
  for (const double s : path(0.0, sa_t(), 50)) {
    EXPECT_NEAR(irr.g_over_c(s, h), env.g_over_c(s), 1e-14 * env.s2t) << s;
  }
}

TEST_P(RockLawTest, ElasticRetracesTheEnvelope) {
  RockElasticLaw::History h;
  const auto out = path(0.0, sa_t(), 40), back = path(sa_t(), sa_c(), 80);
  for (const auto* leg : {&out, &back}) {
    for (const double s : *leg) {
      EXPECT_EQ(ela.g_over_c(s, h), env.g_over_c(s)) << s;
      EXPECT_EQ(ela.damage(s, h), env.alpha(s)) << s;
      EXPECT_EQ(ela.work_over_c(s, h), env.work_over_c(s)) << s;
      EXPECT_FALSE(ela.breaks(s, h));
    }
  }
  EXPECT_EQ(ela.damage(0.0, h), 0.0);  // heals on return to the linear band
}

TEST_P(RockLawTest, BondsPastTheFractureStretchesBreak) {
  for (const double sf : {env.st, env.sc}) {
    const double past = 1.001 * sf, before = 0.999 * sf;
    RockElasticLaw::History he;
    EXPECT_FALSE(ela.breaks(before, he));
    EXPECT_TRUE(ela.breaks(past, he));
    EXPECT_EQ(ela.g_over_c(past, he), 0.0);
    EXPECT_EQ(ela.work_over_c(past, he), 0.0);
    EXPECT_EQ(ela.damage(past, he), 1.0);

    RockIrreversibleLaw<>::History h;
    irr.g_over_c(before, h);
    EXPECT_FALSE(irr.breaks(before, h));
    EXPECT_EQ(irr.g_over_c(past, h), 0.0);
    EXPECT_TRUE(irr.breaks(past, h));
    // Broken for good, in either sign, and holding no energy.
    for (const double s : {0.5 * env.s1t, 0.0, 0.5 * env.s1c, -past}) {
      EXPECT_EQ(irr.g_over_c(s, h), 0.0) << s;
      EXPECT_TRUE(irr.breaks(s, h)) << s;
      EXPECT_EQ(irr.damage(s, h), 1.0) << s;
      EXPECT_EQ(irr.work_over_c(s, h), 0.0) << s;
    }
  }
}

// A bond unloaded inside its envelope has done the envelope work to s_h less the recoverable
// triangle (docs/model.md §4), which is also the integral of g along the path it took.
TEST_P(RockLawTest, UnloadedBondWorkIsEnvelopeWorkLessTheRecoverableTriangle) {
  for (const double sa : {sa_t(), sa_c()}) {
    RockIrreversibleLaw<>::History h;
    double path_work = 0.0, prev = 0.0, gprev = 0.0;
    const auto step = [&](double s) {  // trapezoids: exact on the linear secant legs
      const double g = irr.g_over_c(s, h);
      path_work += 0.5 * (g + gprev) * (s - prev);
      prev = s, gprev = g;
    };
    for (const double s : path(0.0, sa, 100)) irr.g_over_c(s, h);
    const double sh = sa > 0 ? irr.s_max(h) : irr.s_min(h);
    const double wh = env.work_over_c(sh), gh = env.g_over_c(sh);
    prev = sh, gprev = gh, path_work = wh;
    for (const double s : path(sh, 0.2 * sh, 40)) {
      step(s);
      const double expect = wh - 0.5 * gh * sh * (1.0 - (s / sh) * (s / sh));
      EXPECT_NEAR(irr.work_over_c(s, h), expect, 1e-13 * wh) << s;
      EXPECT_NEAR(irr.work_over_c(s, h), path_work, 1e-12 * wh) << s;
    }
    const double dissipated = wh - 0.5 * gh * sh;
    EXPECT_GT(dissipated, 0.0);
    EXPECT_NEAR(irr.work_over_c(0.0, h), dissipated, 1e-13 * wh);
    // Into the other, undamaged sign the bond stores c s^2 / 2 on top of what it dissipated.
    const double s = 0.5 * (sa > 0 ? env.s1c : env.s1t);
    EXPECT_NEAR(irr.work_over_c(s, h), dissipated + 0.5 * s * s, 1e-13 * wh);
  }
}

// A bond taken to both ends of the linear band, and back, is still undamaged.
TEST_P(RockLawTest, BondWithinTheLinearBandStaysUndamaged) {
  RockIrreversibleLaw<>::History h;
  for (const double s : {env.s1c, 0.5 * env.s1c, 0.0, 0.5 * env.s1t, env.s1t, 0.0, 0.7 * env.s1c}) {
    EXPECT_EQ(irr.g_over_c(s, h), s);
    EXPECT_EQ(irr.damage(s, h), 0.0);
    EXPECT_DOUBLE_EQ(irr.work_over_c(s, h), 0.5 * s * s);
  }
}

// The float History stores each extreme as a float no farther from zero, and at most about one
// float ulp inside it.
TEST(RockIrreversibleLaw, FloatHistoryRoundsInward) {
  using Store = FloatExtremes<float>;
  for (int i = 0; i < 20000; ++i) {
    const double x = (i % 2 ? -1.0 : 1.0) * 1e-5 * std::exp(1e-3 * i);  // 1e-5 .. 5e-3
    const float f = Store::inward(x);
    ASSERT_LE(std::abs(double(f)), std::abs(x)) << x;
    const float beyond = std::nextafter(std::nextafter(f, 2.0f * f), 2.0f * f);
    ASSERT_GT(std::abs(double(beyond)), std::abs(x)) << x;  // at most 2 ulp inside
  }
  EXPECT_EQ(Store::inward(0.0), 0.0f);
}

// The 16-bit History: each extreme's code decodes to a code stretch no farther from zero than it
// and within one code and its guard, 0 inside the linear band, and past the fracture stretch
// once beyond st + one code and its guard.
TEST_P(RockLawTest, Q16HistoryRoundsInwardWithinOneCode) {
  const Q16Extremes q(env);
  for (int i = 0; i <= 200000; ++i) {
    const double s = env.sc * 1.01 + (env.st - env.sc) * 1.02 * i / 200000.0;
    Q16Extremes::History h;
    q.record(h, s);
    const double smax = q.smax(h), smin = q.smin(h);
    if (s <= env.s1t) {
      ASSERT_EQ(Q16Extremes::tensile(h), 0u) << s;
    }
    if (s >= env.s1c) {
      ASSERT_EQ(Q16Extremes::compressive(h), 0u) << s;
    }
    ASSERT_LE(smax, std::max(s, 0.0)) << s;  // never overstated
    ASSERT_GE(smin, std::min(s, 0.0)) << s;
    const double gt = 1.07 * q.dt, gc = 1.07 * q.dc;  // one code and its guard
    if (s > env.s1t + gt && s < env.st + q.dt) {
      ASSERT_GT(smax, s - gt) << s;
    }
    if (s < env.s1c + gc && s > env.sc + q.dc) {
      ASSERT_LT(smin, s - gc) << s;
    }
    if (s <= env.st + q.dt && s >= env.sc + q.dc) {
      ASSERT_FALSE(irr.broken(smax, smin)) << s;
    }
    if (s > env.st + gt || s < env.sc + gc) {
      ASSERT_TRUE(irr.broken(smax, smin)) << s;
    }
  }
  // Codes only grow: a smaller stretch later leaves the extreme as it was.
  Q16Extremes::History h;
  q.record(h, env.s2t);
  const auto t = Q16Extremes::tensile(h);
  q.record(h, env.s1t * 1.01);
  q.record(h, env.s2c);
  EXPECT_EQ(Q16Extremes::tensile(h), t);
  EXPECT_GT(Q16Extremes::compressive(h), 0u);
}

// The 16-bit law (one quotient to record a stretch, `breaks` from the codes) gives bitwise the
// reference arithmetic's force, history and breakage, in doubles and in floats:
// for stretches across both envelopes and at their ends, on histories with codes of every kind
// (fresh, inside, at and around the first code past the fracture stretch, the top codes).
template <class T>
void expect_q16_path_is_the_reference(const MaterialSpec& m) {
  const RockIrreversibleLaw<HistoryPrecision::Q16, T> law(m);
  const test::ReferenceQ16Law<T> ref(m);
  const auto& e = law.env;
  using Bits = std::conditional_t<sizeof(T) == 8, std::uint64_t, std::uint32_t>;
  const std::uint32_t top = std::uint32_t(Q16Extremes::kTop) + 1;
  // The thresholds are the first codes decoding past st and sc.
  const auto at = [](std::uint32_t t, std::uint32_t c) {
    return typename decltype(law)::History{t | c << 16};
  };
  const Q16Extremes& store = law.store;
  const auto tensile = [&](std::uint32_t q) {
    return T(test::code_stretch(q, store.s1t, store.dt));
  };
  const auto compressive = [&](std::uint32_t q) {
    return T(test::code_stretch(q, store.s1c, store.dc));
  };
  ASSERT_GT(tensile(law.qt_past), e.st);
  ASSERT_LE(tensile(law.qt_past - 1), e.st);
  ASSERT_LT(compressive(law.qc_past), e.sc);
  ASSERT_GE(compressive(law.qc_past - 1), e.sc);
  std::vector<std::uint32_t> codes = {0, 1, 2, 777, 32768, top - 2, top - 1, top};
  for (const std::uint32_t q : {law.qt_past, law.qc_past})
    for (const int d : {-2, -1, 0, 1}) codes.push_back(std::min(std::uint32_t(int(q) + d), top));
  std::vector<T> stretches = {T(0), T(-0.0), e.s1t, e.s1c, e.s2t, e.s2c, e.st, e.sc};
  for (const T s : std::vector<T>(stretches))
    for (const T to : {T(-1), T(1)}) stretches.push_back(std::nextafter(s, to));
  for (int i = 0; i <= 4000; ++i)
    stretches.push_back(T(1.05 * e.sc + 1.05 * (e.st - e.sc) * i / 4000));
  for (const std::uint32_t q : codes) {  // the stretches the codes stand for, and next to them
    const T x = tensile(q), y = compressive(q);
    for (const T s : {x, y})
      stretches.insert(stretches.end(), {s, std::nextafter(s, T(-1)), std::nextafter(s, T(1))});
  }
  std::int64_t broken = 0, changed = 0;
  for (const std::uint32_t t : codes)
    for (const std::uint32_t c : codes)
      for (const T s : stretches) {
        auto h = at(t, c), h_ref = h;
        const T g = law.g_over_c(s, h), g_ref = ref.g_over_c(s, h_ref);
        ASSERT_EQ(std::bit_cast<Bits>(g), std::bit_cast<Bits>(g_ref))
            << "t " << t << " c " << c << " s " << s;
        ASSERT_EQ(h.codes, h_ref.codes) << "t " << t << " c " << c << " s " << s;
        const bool b = law.breaks(s, h);
        ASSERT_EQ(b, ref.breaks(s, h_ref)) << "t " << t << " c " << c << " s " << s;
        broken += b;
        changed += h.codes != at(t, c).codes;
      }
  EXPECT_GT(broken, 0);
  EXPECT_GT(changed, 0);
}

TEST_P(RockLawTest, Q16ForceLoopPathIsBitwiseTheReference) {
  expect_q16_path_is_the_reference<double>(GetParam().spec());
  expect_q16_path_is_the_reference<float>(GetParam().spec());
}

INSTANTIATE_TEST_SUITE_P(Params, RockLawTest,
                         ::testing::Values(test::kPaper41, test::kPaper43, test::kAsymmetric),
                         ::testing::PrintToStringParamName());

}  // namespace
}  // namespace pdp
