#include <cmath>
#include <cstdlib>

#include <fmt/format.h>

#include "io/case_schema.hpp"
#include "io/case_toml.hpp"

namespace pdp {

namespace {
// The fewest significant digits that read back as the same double (1e+10, not 10000000000).
// -0.0 is written "-0.0": "-0" would read back as the integer 0, losing the sign (found by
// tests/fuzz).
std::string num(double v) {
  if (v == 0 && std::signbit(v)) return "-0.0";
  for (int p = 1; p < 17; ++p) {
    const std::string t = fmt::format("{:.{}g}", v, p);
    if (std::strtod(t.c_str(), nullptr) == v) return t;
  }
  return fmt::format("{:.17g}", v);
}
std::string point(const Point& p) { return fmt::format("[{}, {}]", num(p[0]), num(p[1])); }
std::string str(const std::string& s) {
  std::string t = "\"";
  for (unsigned char ch : s) {
    if (ch == '"' || ch == '\\')
      t += std::string("\\") + char(ch);
    else if (ch < 0x20 || ch == 0x7f)
      t += fmt::format("\\u{:04X}", ch);
    else
      t += char(ch);
  }
  return t + "\"";
}

std::string toml_value(const KeyValue& v) {
  struct V {
    std::string operator()(double d) const { return num(d); }
    std::string operator()(std::int64_t i) const { return std::to_string(i); }
    std::string operator()(bool b) const { return b ? "true" : "false"; }
    std::string operator()(const std::string& s) const { return str(s); }
    std::string operator()(const std::vector<std::string>& l) const {
      std::string t;
      for (const auto& s : l) t += (t.empty() ? "" : ", ") + str(s);
      return "[" + t + "]";
    }
    std::string operator()(const Point& p) const { return point(p); }
    std::string operator()(const std::vector<Point>& ps) const {
      std::string t;
      for (const auto& p : ps) t += (t.empty() ? "" : ", ") + point(p);
      return "[" + t + "]";
    }
  };
  return std::visit(V{}, v);
}

template <class T>
std::string line(const KeyDef<T>& k, const T& t) {
  return fmt::format("{} = {}{}\n", k.leaf(), toml_value(k.get(t)),
                     k.unit == "-" ? "" : "  # " + k.unit);
}
}  // namespace

std::string to_toml(const Case& c) {
  std::string t;
  std::string section;
  for (const auto& k : case_keys()) {
    if (k.section() != section) {
      section = k.section();
      t += "\n[" + section + "]\n";
    }
    t += line(k, c);
  }
  for (const auto& f : c.flaws) {
    t += "\n[[flaw]]\n";
    for (const auto& k : flaw_keys())
      if (k.kinds.empty() || std::find(k.kinds.begin(), k.kinds.end(), f.kind) != k.kinds.end())
        t += line(k, f);
  }
  return t;
}

Case default_case(const std::vector<std::string>& sets) {
  // The coarse twin of the paper's intact uniaxial compression (4.1): a minute on 2 cores.
  static const char* text = R"(name = "default-intact-compression-coarse"
[specimen]
width = 0.08
height = 0.16
thickness = 1.0
[grid]
dx = 1.0e-3
m = 4
[material]
model = "rock"
E = 13.94e9
nu = 0.3333
density = 2449
ft = 10e6
fc = 117.4e6
gamma_t = 0.8
beta_t = 7.0
gamma_c = 0.8
beta_c = 7.0
[loading]
kind = "displacement"
rate = -5e-8
layers = 3
[solver]
kind = "adr"
steps = 12000
[output]
every = 1000
)";
  return parse_case(text, "", sets);
}

}  // namespace pdp
