// The prototype microelastic brittle law (Eq. 7), the reference model.
#pragma once

#include "materials/bond_law.hpp"

namespace pdp {

template <class T>
struct BasicPmbLaw {
  using Real = T;
  T s0;  // critical stretch

  using History = NoHistory;  // breakage is the one bit, kept as the bond's zeroed coefficient
  static constexpr bool kHasHistory = false;

  T g_over_c(T s, History&) const { return s; }  // Eq. 7: f = c s
  T slope_over_c(T, const History&) const { return T(1); }
  bool breaks(T s, const History&) const { return s > s0; }  // Eq. 7: mu = 0 past s0
  T work_over_c(T s, const History&) const { return T(0.5) * s * s; }
  T damage(T, const History&) const { return T(0); }  // brittle: intact or broken
};
using PmbLaw = BasicPmbLaw<double>;
static_assert(BondLaw<PmbLaw> && BondLaw<BasicPmbLaw<float>>);

}  // namespace pdp
