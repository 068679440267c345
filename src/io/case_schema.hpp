// The one table of case-file keys: for each its dotted name, type, unit, default, allowed
// values and meaning, and the rules that tie keys together. The parser (case_toml.cpp), the
// writer (case_writer.cpp), `pdpipe run --set` and the key reference of cases/README.md
// (`pdpipe keys --markdown`) all read it; the names of the kinds are spelled here only.
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/case.hpp"
#include "core/kind_names.hpp"

namespace pdp {

// A numeric range with open or closed ends, and how to say it.
struct Range {
  static constexpr double kInf = std::numeric_limits<double>::infinity();
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;
  std::string text(const std::string& unit) const;  // "> 0 Pa", "in (0, 1)"
};

enum class KeyType { Number, Integer, Boolean, String, Choice, FieldList, Point, PointList };
using Point = std::array<double, 2>;
// A key's value as the table sees it: kinds and field lists by their names.
using KeyValue = std::variant<double, std::int64_t, bool, std::string, std::vector<std::string>,
                              Point, std::vector<Point>>;

// One key of a struct T (Case, or FlawSpec for the keys of a [[flaw]]).
template <class T>
struct KeyDef {
  std::string name;  // dotted: "material.E"; flaw keys "flaw.length"
  KeyType type;
  std::string unit;                  // "Pa", "m", "-" ...
  Range range;                       // Number, Integer (and the coordinates of points: any finite)
  std::vector<std::string> choices;  // Choice and FieldList entries
  std::string help;
  std::string default_text;     // the reference's default column when not the struct's value
  std::vector<FlawKind> kinds;  // flaw keys: the kinds that take it (empty: all)
  bool required = false;        // flaw keys: must be given for those kinds
  std::function<void(T&, const KeyValue&)> set;  // value already checked against the table
  std::function<KeyValue(const T&)> get;

  std::string section() const;  // "material", "" for top-level keys
  std::string leaf() const;     // "E"
  std::string allowed() const;  // what the reference and the messages say is allowed
};

const std::vector<KeyDef<Case>>& case_keys();
const std::vector<KeyDef<FlawSpec>>& flaw_keys();
const KeyDef<Case>* find_case_key(std::string_view dotted);
// The sections of a case file in the order the writer and the reference use.
const std::vector<std::string>& case_sections();

// A rule between keys, checked on the resolved case (after defaults are filled in): throws
// CaseError naming the key to change.
struct CaseRule {
  std::string text;  // for the reference
  std::function<void(const Case&)> check;
};
const std::vector<CaseRule>& case_rules();
void check_case_rules(const Case& c);

// The markdown key reference (the block between the markers in cases/README.md), and the
// same as plain lines for a terminal.
std::string keys_markdown();
std::string keys_text();

}  // namespace pdp
