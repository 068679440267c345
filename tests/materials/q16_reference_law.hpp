// The 16-bit irreversible rock law as first written: the stretch encoded for both signs (now
// Q16Extremes::record encodes one), and `breaks` decoding the updated history (now it compares
// codes, RockIrreversibleLaw::qt_past). Tests hold the law to it bitwise. It has no linear band, so
// the force loop takes every bond through it.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "materials/rock.hpp"

namespace pdp::test {

// A code's stretch as the force loop computes Q16Extremes::decode, 0 for code 0: where the
// target has FMA (the Release build's -march=native here) g++ contracts s1 + q d to one fma,
// rounded once; without it (the sanitizer build) the product and the sum are rounded apart.
inline double code_stretch(std::uint32_t q, double s1, double d) {
#ifdef __FMA__
  return q == 0 ? 0.0 : std::fma(double(q), d, s1);
#else
  return q == 0 ? 0.0 : s1 + double(q) * d;
#endif
}

template <class T = double>
struct ReferenceQ16Law {
  RockIrreversibleLaw<HistoryPrecision::Q16, T> law;
  using Real = T;
  using History = typename RockIrreversibleLaw<HistoryPrecision::Q16, T>::History;
  static constexpr bool kHasHistory = true;

  explicit ReferenceQ16Law(const MaterialSpec& m) : law(m) {}

  // The stored extremes folded with s, in T.
  T s_max_of(T s, const History& h) const {
    const auto& q = law.store;
    return std::max(T(code_stretch(Q16Extremes::tensile(h), q.s1t, q.dt)), s);
  }
  T s_min_of(T s, const History& h) const {
    const auto& q = law.store;
    return std::min(T(code_stretch(Q16Extremes::compressive(h), q.s1c, q.dc)), s);
  }
  T g_over_c(T s, History& h) const {
    const T smax = s_max_of(s, h), smin = s_min_of(s, h);
    const auto& q = law.store;  // both signs encoded
    const std::uint32_t t = std::max(Q16Extremes::tensile(h), q.encode(s, q.s1t, q.inv_dt));
    const std::uint32_t c = std::max(Q16Extremes::compressive(h), q.encode(s, q.s1c, q.inv_dc));
    h.codes = t | c << 16;
    const T sh = s >= T(0) ? smax : smin;
    return s * law.env.secant(sh, law.broken(smax, smin));
  }
  bool breaks(T s, const History& h) const { return law.broken(s_max_of(s, h), s_min_of(s, h)); }
  T slope_over_c(T s, const History& h) const { return law.slope_over_c(s, h); }
  T work_over_c(T s, const History& h) const { return law.work_over_c(s, h); }
  T damage(T s, const History& h) const { return law.damage(s, h); }
};
static_assert(BondLaw<ReferenceQ16Law<>> && !LinearBand<ReferenceQ16Law<>>);

}  // namespace pdp::test
