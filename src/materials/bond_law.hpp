// The one small interface every bond law implements (cf. CabanaPD's force models): a value
// type, built once per material, whose member functions the generic force loop in
// solvers/force_loop.hpp inlines. All functions are dimensionless: they work with g/c, the
// scalar bond force divided by the micromodulus c, so a law never needs to know c. A law
// computes in its Real, double or float (solver.precision, docs/precision.md); the history it
// keeps does not depend on it.
#pragma once

#include <concepts>

namespace pdp {

// The History of a law that keeps none (one type for both arithmetics of the law).
struct NoHistory {};

template <class L>
concept BondLaw = requires(const L law, typename L::Real s, typename L::History& h,
                           const typename L::History& ch) {
  typename L::Real;  // the arithmetic of the force sweep: double or float
  // Per-bond state the law carries between steps; an empty struct means none is stored.
  typename L::History;
  { L::kHasHistory } -> std::convertible_to<bool>;
  // g(s)/c for the current stretch s; records s in the bond's history first.
  { law.g_over_c(s, h) } -> std::convertible_to<double>;
  // d(g/c)/ds at s with the history frozen: the tangent of the quasi-static solver's Newton
  // iteration. Where the law has a kink at the history's extreme, the loading side's slope
  // (the envelope's) is taken at and past the extreme, so the tangent is one linear map.
  { law.slope_over_c(s, ch) } -> std::convertible_to<double>;
  // True once the bond has broken for good (checked after g_over_c updated the history).
  { law.breaks(s, ch) } -> std::convertible_to<bool>;
  // Work done on the bond per unit bond length, divided by c (docs/model.md §4: omega = |xi| c w).
  { law.work_over_c(s, ch) } -> std::convertible_to<double>;
  // Bond damage alpha in [0, 1] (Eq. 18), 0 in the linear band.
  { law.damage(s, ch) } -> std::convertible_to<double>;
};

// Optional: a linear band of stretches [band_lo(), band_hi()] where, on a bond whose history is
// fresh(h), g/c = s exactly (bitwise), the bond does not break and g_over_c leaves the history
// as it is. The force loop then evaluates such bonds with PMB's arithmetic
// (solvers/force_loop.hpp).
template <class L>
concept LinearBand = BondLaw<L> && requires(const L law, const typename L::History& h) {
  { law.fresh(h) } -> std::convertible_to<bool>;
  { law.band_lo() } -> std::convertible_to<typename L::Real>;
  { law.band_hi() } -> std::convertible_to<typename L::Real>;
};

}  // namespace pdp
