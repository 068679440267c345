// The rock-like bond law of the paper (Eqs. 12-19, 23), as corrected in docs/model.md §3.2 and 4.
// Everything is in units of c (g/c, w/c), so a law never needs the micromodulus.
//
// The force loop inlines these functions for every bond of every step, so they must stay
// vectorisable under the project's -O3 -fno-math-errno (default -ftrapping-math). g++ sinks
// arithmetic that only one arm of a ternary uses into that arm (also when the other arm
// folds it away, as x/1 or float(double(f))), and then will not turn the branch back into a
// vector select, since the arithmetic might trap. So no ternary here has arithmetic in an
// arm: each function picks the *coefficients* of its piece (loop-invariant constants) with
// selects and evaluates one polynomial, and a broken bond is the piece whose coefficients are
// all zero. The one division, by s in the secant of Eq. 18, has a denominator never zero.
// Checked with -fopt-info-vec (g++ 12, x86-64 and x86-64-v3): a loop over bonds of either law's
// g_over_c, of breaks alone or of damage vectorises; work_over_c (output only) does not, and a
// loop fusing g_over_c with a `breaks ? 0 : mu` update branched in that check.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "core/case.hpp"
#include "materials/bond_law.hpp"

namespace pdp {

// The loading envelope of one material: the stretches of Eqs. 14-15 and the parabola
// constants of Eqs. 12-13, all divided by c. Compression stretches are negative.
struct RockEnvelope {
  double s1t, s2t, st;  // tension: end of linear band, peak, fracture (0 < s1t < s2t < st)
  double s1c, s2c, sc;  // compression: the same, negative (sc < s2c < s1c < 0)
  double A, B, C;       // compression parabola g/c = A s^2 + B s + C (Eq. 12)
  double D, Ep, F;      // tension parabola g/c = D s^2 + E' s + F (Eq. 13); Ep is E'
  // Antiderivative constants: w/c = ((A/3 s + B/2) s + C) s + Kc on the compression parabola,
  // Kc chosen so w is continuous at s1c (docs/model.md §4); likewise Kt for tension.
  double A3, B2, Kc;
  double D3, Ep2, Kt;

  // Validates the parameters and throws CaseError naming the offending key.
  explicit RockEnvelope(const MaterialSpec& m);

  // True past the fracture stretches, where the bond is broken for good.
  bool beyond(double s) const { return (s > st) | (s < sc); }

  // Coefficients of g/c = (q s + l) s + k on the piece of Eq. 19 holding s; all zero when the
  // bond is broken (past st or sc, or `broken` for a reason the caller knows).
  struct Piece {
    double q, l, k;
  };
  Piece piece(double s, bool broken) const {
    const bool t = s > s1t, c = s < s1c, off = broken | beyond(s);
    return {off ? 0.0 : t ? D : c ? A : 0.0,   // Eqs. 12-13
            off ? 0.0 : t ? Ep : c ? B : 1.0,  // linear band: g/c = s
            off ? 0.0 : t ? F : c ? C : 0.0};
  }

  // Eq. 19: g/c on the loading envelope, 0 past st and sc.
  double g_over_c(double s) const {
    const Piece p = piece(s, false);
    return (p.q * s + p.l) * s + p.k;
  }

  // The secant g/(c s) = 1 - alpha(s), in Eq. 18's form D1 s + E1 + F1/s: 1 in the linear band
  // (k = 0 there, and the denominator is never 0), 0 for a broken bond.
  double secant(double s, bool broken = false) const {
    const Piece p = piece(s, broken);
    // k = 0 in the band, so s + 1 at s = 0 only avoids 0/0 (not a select of s or 1: x/1 folds).
    return p.q * s + p.l + p.k / (s + (s == 0.0 ? 1.0 : 0.0));  // Eq. 18
  }
  // d(g/c)/ds on the envelope (Eq. 19 differentiated), 0 past st and sc.
  double slope_over_c(double s) const {
    const Piece p = piece(s, false);
    return 2.0 * p.q * s + p.l;
  }
  // Eq. 18: bond damage on the envelope, 0 in the linear band, 1 past st and sc.
  double alpha(double s) const { return 1.0 - secant(s); }

  // docs/model.md §4 (corrected Eq. 23): w/c = integral of g/c from 0 to s along the envelope,
  // constant past st and sc (the bond's fracture work); 0 when `broken` (holds no energy).
  double work_over_c(double s, bool broken = false) const {
    const double x = std::min(std::max(s, sc), st);
    const bool t = x > s1t, c = x < s1c;
    const double a3 = broken ? 0.0 : t ? D3 : c ? A3 : 0.0;
    const double a2 = broken ? 0.0 : t ? Ep2 : c ? B2 : 0.5;  // linear band: s^2/2
    const double a1 = broken ? 0.0 : t ? F : c ? C : 0.0;
    const double a0 = broken ? 0.0 : t ? Kt : c ? Kc : 0.0;
    return ((a3 * x + a2) * x + a1) * x + a0;
  }

  // Work dissipated by a bond loaded to s_h and unloaded along its secant to zero: the envelope
  // work less the recoverable triangle (docs/model.md §4); 0 in the linear band and when `broken`.
  double dissipated_over_c(double sh, bool broken = false) const {
    return work_over_c(sh, broken) - 0.5 * secant(sh, broken) * sh * sh;
  }
};

// The literal reading of the paper: alpha from the current stretch; a bond past st or sc breaks,
// and the solver then zeroes it for good.
struct RockElasticLaw {
  RockEnvelope env;

  struct History {};
  static constexpr bool kHasHistory = false;

  explicit RockElasticLaw(const MaterialSpec& m) : env(m) {}

  double g_over_c(double s, History&) const { return env.g_over_c(s); }  // Eq. 19
  double slope_over_c(double s, const History&) const { return env.slope_over_c(s); }
  bool breaks(double s, const History&) const { return env.beyond(s); }
  // A broken bond holds no energy (docs/model.md §4).
  double work_over_c(double s, const History&) const {
    return env.work_over_c(s, env.beyond(s));
  }
  double damage(double s, const History&) const { return env.alpha(s); }  // Eq. 18

  // LinearBand: in [s1c, s1t] Eq. 19 is g/c = (0 s + 1) s + 0 = s.
  bool fresh(const History&) const { return true; }
  double band_lo() const { return env.s1c; }
  double band_hi() const { return env.s1t; }
};
static_assert(BondLaw<RockElasticLaw>);

// The two extremes an irreversible bond keeps, stored in one of the widths of HistoryPrecision.
// Each store hands back an extreme no farther from zero than the true one, so the History never
// overstates it: a bond that only reached s1 stays undamaged, one that only reached st does
// not break. smax/smin decode, record folds the current stretch in.
template <class T>
struct FloatExtremes {
  struct History {
    T s_max = 0;  // largest tensile stretch seen, >= 0 (rounded inward)
    T s_min = 0;  // most negative compressive stretch seen, <= 0 (rounded inward)
  };
  explicit FloatExtremes(const RockEnvelope&) {}
  // A T no farther from zero than x and within one ulp of it. For float, shrinking by 2^-24
  // first makes round-to-nearest land inside, since half a float ulp is <= 2^-24 |x|.
  static T inward(double x) {
    if constexpr (sizeof(T) == sizeof(double))
      return x;
    else
      return T(x * (1.0 - 0x1p-24));
  }
  double smax(const History& h) const { return double(h.s_max); }
  double smin(const History& h) const { return double(h.s_min); }
  void record(History& h, double s) const {
    h.s_max = std::max(h.s_max, inward(s));  // kept when s is not past it: no drift
    h.s_min = std::min(h.s_min, inward(s));
  }
};

// 16 bits per extreme (README "Speed and memory"): below s1t (above s1c) the extreme does not
// change the law, so code 0 stands for "not past the linear band" (decoded as 0) and codes
// 1..kTop step evenly through (s1t, st] (and [sc, s1c)); kTop + 1 decodes past st, as a broken
// bond's history may. A code is the largest whose stretch does not exceed the extreme, less a
// guard of at most kTop 2^-20 < 1/15 of a step (shrunk_inverse), so it understates the extreme
// by less than 1.07 steps of (st - s1t)/kTop. Only a bond unloading or reloading
// below its extreme sees the difference: one loading past it reads the current stretch.
// The two codes share one 32-bit word (tensile low, compressive high): g++ 12 vectorises the
// force loop with 32-bit integers beside the doubles, not with 16-bit ones.
struct Q16Extremes {
  struct History {
    std::uint32_t codes = 0;
  };
  static constexpr double kTop = 65534;
  double s1t, dt, inv_dt;  // tensile code q stands for s1t + q dt
  double s1c, dc, inv_dc;  // compressive: s1c + q dc, dc < 0
  // 1/step shrunk by a relative eps, so that the truncated quotient is never one code too far
  // however it rounds: with u = 2^-53, q d <= (s - s1)(1 - eps)(1 + 6u), and decode(q) <= s
  // holds once (s - s1)(eps - 6u) exceeds the last rounding, u s. For q >= 1, s - s1 >= d, and
  // s/d <= 1 + kTop s2/(s2 - s1): eps = 1e-15 kTop s2/(s2 - s1), at least 2^-20, is ample.
  static double shrunk_inverse(double s1, double s2) {
    const double eps = std::max(0x1p-20, 1e-15 * kTop * std::abs(s2 / (s2 - s1)));
    return kTop / (s2 - s1) * (1.0 - eps);
  }
  explicit Q16Extremes(const RockEnvelope& e)
      : s1t(e.s1t),
        dt((e.st - e.s1t) / kTop),
        inv_dt(shrunk_inverse(e.s1t, e.st)),
        s1c(e.s1c),
        dc((e.sc - e.s1c) / kTop),
        inv_dc(shrunk_inverse(e.s1c, e.sc)) {}
  // Code 0 for both signs: never past the linear band.
  static bool fresh(const History& h) { return h.codes == 0; }
  static std::uint32_t tensile(const History& h) { return h.codes & 0xffffu; }
  static std::uint32_t compressive(const History& h) { return h.codes >> 16; }
  // Arithmetic only, no select with arithmetic in an arm (see the top of this file).
  static double decode(double q, double s1, double d) { return double(q != 0.0) * s1 + q * d; }
  // The largest code whose stretch lies no farther from zero than s (0 within the band): the
  // truncated (shrunk) quotient, in doubles up to the one conversion so that g++ vectorises it.
  static std::uint32_t encode(double s, double s1, double inv_d) {
    return std::uint32_t(std::int32_t(std::min(std::max((s - s1) * inv_d, 0.0), kTop + 1)));
  }
  double smax(const History& h) const { return decode(double(tensile(h)), s1t, dt); }
  double smin(const History& h) const { return decode(double(compressive(h)), s1c, dc); }
  void record(History& h, double s) const {
    const std::uint32_t t = std::max(tensile(h), encode(s, s1t, inv_dt));
    const std::uint32_t c = std::max(compressive(h), encode(s, s1c, inv_dc));
    h.codes = t | c << 16;
  }
};

template <HistoryPrecision P>
using ExtremeStore = std::conditional_t<
    P == HistoryPrecision::Q16, Q16Extremes,
    FloatExtremes<std::conditional_t<P == HistoryPrecision::Fp32, float, double>>>;

// The default (docs/model.md §3.2 "irreversible"): each sign keeps its own extreme stretch; inside
// its envelope a bond unloads and reloads along the secant through that extreme, so damage never
// heals, and tensile damage does not soften compression nor the reverse.
template <HistoryPrecision P = kDefaultHistoryPrecision>
struct RockIrreversibleLaw {
  RockEnvelope env;
  ExtremeStore<P> store;

  using History = typename ExtremeStore<P>::History;
  static constexpr bool kHasHistory = true;

  explicit RockIrreversibleLaw(const MaterialSpec& m) : env(m), store(env) {}

  // The stored extremes, and the extremes including the current stretch, which is exact where
  // the storage rounds it.
  double s_max(const History& h) const { return store.smax(h); }
  double s_min(const History& h) const { return store.smin(h); }
  double s_max_of(double s, const History& h) const { return std::max(store.smax(h), s); }
  double s_min_of(double s, const History& h) const { return std::min(store.smin(h), s); }
  // Ever past st or sc: carries nothing in either sign.
  bool broken(double smax, double smin) const { return (smax > env.st) | (smin < env.sc); }

  // Eq. 16 with alpha frozen at the extreme of the current sign: g/c = s (1 - alpha(s_h)).
  double g_over_c(double s, History& h) const {
    const double smax = s_max_of(s, h), smin = s_min_of(s, h);
    store.record(h, s);
    const double sh = s >= 0.0 ? smax : smin;
    return s * env.secant(sh, broken(smax, smin));
  }
  // At or past the extreme of its sign a bond loads along the envelope; inside, along the
  // secant through that extreme.
  double slope_over_c(double s, const History& h) const {
    const double smax = s_max_of(s, h), smin = s_min_of(s, h);
    const bool gone = broken(smax, smin);
    const bool loading = s >= 0.0 ? s >= s_max(h) : s <= s_min(h);
    const double sh = s >= 0.0 ? smax : smin;
    return gone ? 0.0 : loading ? env.slope_over_c(s) : env.secant(sh);
  }
  bool breaks(double s, const History& h) const {
    return broken(s_max_of(s, h), s_min_of(s, h));
  }
  // Work done on the bond: what both signs dissipated plus what the current secant stores,
  // 1/2 s^2 (1 - alpha(s_h)). With one sign loaded this is docs/model.md §4's
  // w(s_h) - 1/2 g(s_h) s_h (1 - (s/s_h)^2); summing both signs keeps it continuous at s = 0.
  // A broken bond holds none (docs/model.md §4).
  double work_over_c(double s, const History& h) const {
    const double smax = s_max_of(s, h), smin = s_min_of(s, h);
    const bool gone = broken(smax, smin);
    const double sh = s >= 0.0 ? smax : smin;
    return env.dissipated_over_c(smax, gone) + env.dissipated_over_c(smin, gone) +
           0.5 * env.secant(sh, gone) * s * s;
  }
  // The larger of the two alphas (Eq. 18); 1 once broken.
  double damage(double s, const History& h) const {
    return std::max(env.alpha(s_max_of(s, h)), env.alpha(s_min_of(s, h)));
  }

  // LinearBand, with the 16-bit store: a fresh history (code 0, which decodes as 0) and s in
  // [s1c, s1t] give s_h = s in the band, so g/c = s (1 - 0), and encode s as code 0 again.
  // The float stores keep the exact extreme even in the band, so their history changes there.
  bool fresh(const History& h) const requires(P == HistoryPrecision::Q16) { return store.fresh(h); }
  double band_lo() const requires(P == HistoryPrecision::Q16) { return env.s1c; }
  double band_hi() const requires(P == HistoryPrecision::Q16) { return env.s1t; }
};
static_assert(BondLaw<RockIrreversibleLaw<HistoryPrecision::Q16>>);
static_assert(BondLaw<RockIrreversibleLaw<HistoryPrecision::Fp32>>);
static_assert(BondLaw<RockIrreversibleLaw<HistoryPrecision::Fp64>>);
static_assert(LinearBand<RockElasticLaw> && LinearBand<RockIrreversibleLaw<HistoryPrecision::Q16>>);
static_assert(sizeof(RockIrreversibleLaw<HistoryPrecision::Q16>::History) == 4);
static_assert(sizeof(RockIrreversibleLaw<HistoryPrecision::Fp32>::History) == 8);

}  // namespace pdp
