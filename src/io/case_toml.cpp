#include "io/case_toml.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include "core/errors.hpp"

namespace pdp {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// A numeric range with open or closed ends, and how to say it.
struct Range {
  double lo = -kInf, hi = kInf;
  bool lo_open = false, hi_open = false;
  bool contains(double v) const {
    return std::isfinite(v) && (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi);
  }
  std::string text(const std::string& unit) const {
    const std::string u = unit.empty() ? "" : " " + unit;
    if (lo == -kInf && hi == kInf) return "a finite number" + u;
    if (hi == kInf) return fmt::format("{} {:g}{}", lo_open ? ">" : ">=", lo, u);
    if (lo == -kInf) return fmt::format("{} {:g}{}", hi_open ? "<" : "<=", hi, u);
    return fmt::format("in {}{:g}, {:g}{}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]", u);
  }
};
constexpr Range positive{0, kInf, true, false};
constexpr Range non_negative{0, kInf, false, false};

// Reads the keys of one table, remembering which were used so unknown ones can be refused.
class Section {
 public:
  Section(const toml::table* table, std::string prefix) : t_(table), prefix_(std::move(prefix)) {}

  const toml::node* get(const std::string& key) {
    used_.insert(key);
    return t_ ? t_->get(key) : nullptr;
  }
  std::string path(const std::string& key) const {
    return prefix_.empty() ? key : prefix_ + "." + key;
  }
  [[noreturn]] void fail(const std::string& key, const std::string& msg) const {
    throw CaseError(path(key), msg);
  }

  double number(const std::string& key, double def, Range range, const std::string& unit,
                bool required = false) {
    const toml::node* n = get(key);
    if (!n) {
      if (required) fail(key, fmt::format("is required: a number {}", range.text(unit)));
      return def;
    }
    double v;
    if (auto d = n->value_exact<double>())
      v = *d;
    else if (auto i = n->value_exact<std::int64_t>())
      v = double(*i);
    else
      fail(key, fmt::format("must be a number {}, got {}", range.text(unit), type_name(*n)));
    if (!range.contains(v)) fail(key, fmt::format("must be {}, got {:g}", range.text(unit), v));
    return v;
  }
  int integer(const std::string& key, int def, int lo, int hi) {
    const toml::node* n = get(key);
    if (!n) return def;
    auto i = n->value_exact<std::int64_t>();
    if (!i) fail(key, fmt::format("must be an integer in [{}, {}], got {}", lo, hi, type_name(*n)));
    if (*i < lo || *i > hi) fail(key, fmt::format("must be an integer in [{}, {}], got {}", lo, hi, *i));
    return int(*i);
  }
  bool boolean(const std::string& key, bool def) {
    const toml::node* n = get(key);
    if (!n) return def;
    auto b = n->value_exact<bool>();
    if (!b) fail(key, fmt::format("must be true or false, got {}", type_name(*n)));
    return *b;
  }
  std::string string(const std::string& key, const std::string& def) {
    const toml::node* n = get(key);
    if (!n) return def;
    auto s = n->value_exact<std::string>();
    if (!s) fail(key, fmt::format("must be a string, got {}", type_name(*n)));
    return *s;
  }
  std::string choice(const std::string& key, const std::string& def,
                     const std::vector<std::string>& allowed) {
    std::string v = string(key, def);
    for (const auto& a : allowed)
      if (v == a) return v;
    fail(key, fmt::format("must be one of \"{}\", got \"{}\"", fmt::join(allowed, "\", \""), v));
  }
  std::array<double, 2> point(const std::string& key, std::array<double, 2> def, bool required) {
    const toml::node* n = get(key);
    if (!n) {
      if (required) fail(key, "is required: [x, y] in m");
      return def;
    }
    return as_point(*n, path(key));
  }
  static std::array<double, 2> as_point(const toml::node& n, const std::string& where) {
    const toml::array* a = n.as_array();
    if (!a || a->size() != 2 || !(*a)[0].is_number() || !(*a)[1].is_number())
      throw CaseError(where, "must be a point [x, y] of two numbers (m)");
    auto num = [](const toml::node& x) {
      if (auto d = x.value_exact<double>()) return *d;
      return double(*x.value_exact<std::int64_t>());
    };
    return {num((*a)[0]), num((*a)[1])};
  }
  // Refuses keys this section does not know.
  void finish() const {
    if (!t_) return;
    for (const auto& [k, v] : *t_) {
      const std::string key(k.str());
      if (!used_.count(key))
        fail(key, fmt::format("unknown key; [{}] takes: {}", prefix_.empty() ? "top level" : prefix_,
                              fmt::join(used_, ", ")));
    }
  }
  static std::string type_name(const toml::node& n) {
    switch (n.type()) {
      case toml::node_type::string: return "a string";
      case toml::node_type::integer: return "an integer";
      case toml::node_type::floating_point: return "a float";
      case toml::node_type::boolean: return "a boolean";
      case toml::node_type::array: return "an array";
      case toml::node_type::table: return "a table";
      default: return "a date or time";
    }
  }

 private:
  const toml::table* t_;
  std::string prefix_;
  std::set<std::string> used_;
};

const toml::table* subtable(const toml::table& root, const std::string& name) {
  const toml::node* n = root.get(name);
  if (!n) return nullptr;
  if (!n->is_table()) throw CaseError(name, "must be a table [" + name + "]");
  return n->as_table();
}

void read_flaws(const toml::table& root, Case& c) {
  const toml::node* n = root.get("flaw");
  if (!n) return;
  const toml::array* arr = n->as_array();
  if (!arr) throw CaseError("flaw", "must be an array of tables [[flaw]]");
  for (std::size_t i = 0; i < arr->size(); ++i) {
    const std::string where = fmt::format("flaw[{}]", i);
    const toml::table* t = (*arr)[i].as_table();
    if (!t) throw CaseError(where, "must be a table [[flaw]]");
    Section s(t, where);
    FlawSpec f;
    f.kind = s.choice("kind", "straight", {"straight", "sinusoid", "polyline"});
    f.width = s.number("width", 0.0, non_negative, "m");
    if (f.kind == "polyline") {
      const toml::node* p = s.get("points");
      const toml::array* pts = p ? p->as_array() : nullptr;
      if (!pts || pts->size() < 2)
        s.fail("points", "is required for a polyline: at least two points [[x, y], ...] (m)");
      for (std::size_t q = 0; q < pts->size(); ++q)
        f.points.push_back(Section::as_point((*pts)[q], fmt::format("{}.points[{}]", where, q)));
    } else {
      f.center = s.point("center", {0.0, 0.0}, false);
      f.length = s.number("length", 0.0, positive, "m", true);
      f.angle_deg = s.number("angle_deg", 0.0, Range{-360, 360}, "deg");
    }
    s.finish();
    c.flaws.push_back(f);
  }
}

Case parse_root(const toml::table& root, const std::filesystem::path& file) {
  Case c;
  c.source = file;
  Section top(&root, "");
  c.name = top.string("name", file.empty() ? "default" : file.stem().string());
  for (char ch : c.name)
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '-' || ch == '_' || ch == '.'))
      top.fail("name", "may hold only letters, digits, '-', '_' and '.', got \"" + c.name + "\"");
  for (const char* t : {"specimen", "grid", "material", "loading", "solver", "output", "flaw"})
    top.get(t);
  top.finish();

  {
    Section s(subtable(root, "specimen"), "specimen");
    auto& p = c.specimen;
    p.width = s.number("width", p.width, Range{0, 100, true, false}, "m");
    p.height = s.number("height", p.height, Range{0, 100, true, false}, "m");
    p.thickness = s.number("thickness", p.thickness, Range{0, 100, true, false}, "m");
    p.geo = s.string("geo", "");
    s.finish();
    if (!p.geo.empty()) {
      const auto path = file.parent_path() / p.geo;
      if (!std::filesystem::exists(path))
        s.fail("geo", "names a file that does not exist: " + path.string());
    }
  }
  {
    Section s(subtable(root, "grid"), "grid");
    auto& g = c.grid;
    g.kind = s.choice("kind", g.kind, {"uniform", "mesh"});
    const double smallest = std::min(c.specimen.width, c.specimen.height);
    g.dx = s.number("dx", g.dx, Range{0, smallest / 4, true, false}, "m (a quarter of the specimen's smaller side at most)");
    g.m = s.integer("m", g.m, 1, 10);
    s.finish();
  }
  {
    Section s(subtable(root, "material"), "material");
    auto& m = c.material;
    m.model = s.choice("model", m.model, {"pmb", "rock"});
    m.E = s.number("E", m.E, positive, "Pa");
    m.nu = s.number("nu", m.nu, Range{0, 0.5, true, true}, "");
    m.density = s.number("density", m.density, positive, "kg/m^3");
    m.s0 = s.number("s0", m.s0, Range{0, 1, true, true}, "");
    m.ft = s.number("ft", m.ft, positive, "Pa");
    m.fc = s.number("fc", m.fc, positive, "Pa");
    const Range gamma{0, 1, true, true}, beta{1, kInf, true, false};
    m.gamma_t = s.number("gamma_t", m.gamma_t, gamma, "(0 < gamma_t < 1)");
    m.beta_t = s.number("beta_t", m.beta_t, beta, "(beta_t > 1)");
    m.gamma_c = s.number("gamma_c", m.gamma_c, gamma, "(0 < gamma_c < 1)");
    m.beta_c = s.number("beta_c", m.beta_c, beta, "(beta_c > 1)");
    m.history = s.choice("history", m.history, {"irreversible", "elastic"});
    s.finish();
  }
  {
    Section s(subtable(root, "loading"), "loading");
    auto& l = c.loading;
    l.kind = s.choice("kind", l.kind, {"displacement", "traction"});
    l.rate = s.number("rate", l.rate, Range{-c.grid.dx, c.grid.dx}, "m per step or m/s (|rate| <= dx)");
    l.layers = s.integer("layers", l.layers, 1, 20);
    l.lateral = s.choice("lateral", l.lateral, {"free", "fixed"});
    l.sigma_x = s.number("sigma_x", l.sigma_x, Range{-1e10, 1e10}, "Pa");
    l.sigma_y = s.number("sigma_y", l.sigma_y, Range{-1e10, 1e10}, "Pa");
    l.ramp_steps = s.number("ramp_steps", l.ramp_steps, non_negative, "steps");
    l.end = s.number("end", l.end, Range{-1, 1}, "m (final displacement of each layer)");
    s.finish();
  }
  {
    Section s(subtable(root, "solver"), "solver");
    auto& v = c.solver;
    v.kind = s.choice("kind", v.kind, {"adr", "explicit", "quasistatic"});
    const bool qs = v.kind == "quasistatic";
    v.steps = s.integer("steps", v.steps, 1, 1000000000);
    v.dt = s.number("dt", v.kind == "explicit" ? 0.0 : 1.0,
                    v.kind == "explicit" ? non_negative : positive,
                    v.kind == "explicit" ? "s (0: 0.8 x the stable step)" : "(pseudo time step)");
    v.iterations_per_step = s.integer("iterations_per_step", v.iterations_per_step, 1, 1000000);
    v.tolerance = s.number("tolerance", qs ? kQuasiStaticTolerance : v.tolerance,
                           qs ? Range{0, 1, true, true} : Range{0, 1, false, true},
                           "(relative residual)");
    // The load level runs in m (displacement) or as the factor 0..1 of the tractions.
    const double span = c.loading.kind == "displacement" ? std::abs(c.loading.end) : 1.0;
    v.max_increment = s.number("max_increment", span / kQuasiStaticIncrements, positive,
                               "(m, or traction factor)");
    v.min_increment = s.number("min_increment", v.max_increment / 256,
                               Range{0, v.max_increment, true, false}, "(<= max_increment)");
    v.max_iterations = s.integer("max_iterations", v.max_iterations, 1, 100000000);
    v.max_broken_share = s.number("max_broken_share", v.max_broken_share, Range{0, 1, true, false}, "");
    v.surface_correction = s.boolean("surface_correction", v.surface_correction);
    s.finish();
  }
  {
    Section s(subtable(root, "output"), "output");
    auto& o = c.output;
    o.every = s.integer("every", o.every, 0, 1000000000);
    if (const toml::node* n = s.get("fields")) {
      const toml::array* a = n->as_array();
      if (!a) s.fail("fields", "must be an array of strings");
      const std::vector<std::string> allowed = {"damage", "bond_damage", "strain_energy_density",
                                                "displacement"};
      o.fields.clear();
      for (const auto& e : *a) {
        auto v = e.value_exact<std::string>();
        if (!v || std::find(allowed.begin(), allowed.end(), *v) == allowed.end())
          s.fail("fields", fmt::format("entries must be among \"{}\"", fmt::join(allowed, "\", \"")));
        o.fields.push_back(*v);
      }
    }
    s.finish();
  }
  read_flaws(root, c);

  if (c.solver.kind == "quasistatic" && c.loading.kind == "displacement" && c.loading.end == 0.0)
    throw CaseError("loading.end", "must not be 0 for solver.kind = \"quasistatic\": it is the "
                                   "final displacement of each layer (m, < 0 compresses)");
  if (c.grid.kind == "mesh" && c.loading.kind == "displacement")
    throw CaseError("grid.kind", "\"mesh\" supports loading.kind = \"traction\" only: boundary "
                                 "layers are rows of the uniform grid");
  return c;
}

}  // namespace

CaseFileError case_file_error(const Case& kase, const CaseError& e) {
  const std::string where = kase.source.empty() ? "<built-in case>" : kase.source.string();
  return CaseFileError(fmt::format("{}: {}: {}", where, e.key(), e.what()));
}

Case parse_case(const std::string& text, const std::filesystem::path& file) {
  const std::string where = file.empty() ? "<built-in case>" : file.string();
  try {
    toml::table root = toml::parse(text, file.string());
    return parse_root(root, file);
  } catch (const toml::parse_error& e) {
    throw CaseFileError(fmt::format("{}:{}:{}: TOML syntax error: {}", where,
                                    e.source().begin.line, e.source().begin.column,
                                    e.description()));
  } catch (const CaseError& e) {
    throw CaseFileError(fmt::format("{}: {}: {}", where, e.key(), e.what()));
  }
}

Case load_case(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw CaseFileError(file.string() + ": cannot open the case file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_case(ss.str(), file);
}

std::vector<std::string> case_warnings(const Case& c) {
  std::vector<std::string> w;
  if (std::abs(c.material.nu - 1.0 / 3.0) > 0.02)
    w.push_back(fmt::format("material.nu = {:g}: bond-based PD in 2D has an effective Poisson "
                            "ratio of 1/3 whatever nu says; nu only scales the micromodulus (Eq. 6)",
                            c.material.nu));
  return w;
}

}  // namespace pdp
