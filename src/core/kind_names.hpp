// Case-file names of the kinds of core/case.hpp, the only place they are spelled; part of the
// key table of io/case_schema.hpp, kept here so that geometry and messages can name a kind
// without depending on the TOML layer.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/case.hpp"

namespace pdp {

// Case-file names of each kind, indexed by the enum's value.
template <class E>
struct EnumNames;
template <>
struct EnumNames<GridKind> {
  static constexpr std::array<std::string_view, 2> names{"uniform", "mesh"};
};
template <>
struct EnumNames<MaterialModel> {
  static constexpr std::array<std::string_view, 2> names{"pmb", "rock"};
};
template <>
struct EnumNames<History> {
  static constexpr std::array<std::string_view, 2> names{"irreversible", "elastic"};
};
template <>
struct EnumNames<HistoryPrecision> {
  static constexpr std::array<std::string_view, 3> names{"16bit", "fp32", "fp64"};
};
template <>
struct EnumNames<LoadingKind> {
  static constexpr std::array<std::string_view, 2> names{"displacement", "traction"};
};
template <>
struct EnumNames<Lateral> {
  static constexpr std::array<std::string_view, 2> names{"free", "fixed"};
};
template <>
struct EnumNames<SolverKind> {
  static constexpr std::array<std::string_view, 3> names{"adr", "explicit", "quasistatic"};
};
template <>
struct EnumNames<InnerSolver> {
  static constexpr std::array<std::string_view, 2> names{"adr", "newton"};
};
template <>
struct EnumNames<Precision> {
  static constexpr std::array<std::string_view, 2> names{"fp64", "fp32"};
};
template <>
struct EnumNames<AfterLimit> {
  static constexpr std::array<std::string_view, 2> names{"stop", "relax"};
};
template <>
struct EnumNames<FlawKind> {
  static constexpr std::array<std::string_view, 3> names{"straight", "sinusoid", "polyline"};
};
template <>
struct EnumNames<OutputField> {
  static constexpr std::array<std::string_view, kOutputFields> names{
      "damage", "bond_damage", "strain_energy_density", "displacement"};
};

template <class E>
std::string name_of(E e) {
  return std::string(EnumNames<E>::names[std::size_t(e)]);
}
template <class E>
std::optional<E> enum_named(std::string_view s) {
  for (std::size_t i = 0; i < EnumNames<E>::names.size(); ++i)
    if (EnumNames<E>::names[i] == s) return E(i);
  return std::nullopt;
}
template <class E>
std::vector<std::string> names_of() {
  return {EnumNames<E>::names.begin(), EnumNames<E>::names.end()};
}

}  // namespace pdp
