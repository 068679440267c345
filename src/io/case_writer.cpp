#include <fmt/format.h>

#include "io/case_toml.hpp"

namespace pdp {

namespace {
// Shortest text that reads back as the same double.
std::string num(double v) { return fmt::format("{}", v); }
std::string str(const std::string& s) { return "\"" + s + "\""; }
std::string point(const std::array<double, 2>& p) { return "[" + num(p[0]) + ", " + num(p[1]) + "]"; }
}  // namespace

std::string to_toml(const Case& c) {
  std::string t;
  auto line = [&](const std::string& key, const std::string& value, const std::string& unit) {
    t += fmt::format("{} = {}{}\n", key, value, unit.empty() ? "" : "  # " + unit);
  };
  line("name", str(c.name), "");
  t += "\n[specimen]\n";
  line("width", num(c.specimen.width), "m");
  line("height", num(c.specimen.height), "m");
  line("thickness", num(c.specimen.thickness), "m");
  if (!c.specimen.geo.empty()) line("geo", str(c.specimen.geo), "outline file, relative to the case");
  t += "\n[grid]\n";
  line("kind", str(c.grid.kind), "");
  line("dx", num(c.grid.dx), "m");
  line("m", std::to_string(c.grid.m), "horizon = m * dx");
  t += "\n[material]\n";
  const auto& m = c.material;
  line("model", str(m.model), "");
  line("E", num(m.E), "Pa");
  line("nu", num(m.nu), "-");
  line("density", num(m.density), "kg/m^3");
  if (m.model == "pmb") {
    line("s0", num(m.s0), "critical stretch, -");
  } else {
    line("ft", num(m.ft), "Pa");
    line("fc", num(m.fc), "Pa");
    line("gamma_t", num(m.gamma_t), "s1t = gamma_t * ft/E");
    line("beta_t", num(m.beta_t), "st = beta_t * ft/E");
    line("gamma_c", num(m.gamma_c), "s1c = gamma_c * (-fc/E)");
    line("beta_c", num(m.beta_c), "sc = beta_c * (-fc/E)");
    line("history", str(m.history), "");
  }
  t += "\n[loading]\n";
  const auto& l = c.loading;
  line("kind", str(l.kind), "");
  if (l.kind == "displacement") {
    if (c.solver.kind == "quasistatic")
      line("end", num(l.end), "m, final displacement of each layer");
    else
      line("rate", num(l.rate), c.solver.kind == "adr" ? "m per step, each layer" : "m/s, each layer");
    line("layers", std::to_string(l.layers), "rows of boundary points");
    line("lateral", str(l.lateral), "");
  } else {
    line("sigma_x", num(l.sigma_x), "Pa, tension positive");
    line("sigma_y", num(l.sigma_y), "Pa, tension positive");
    line("ramp_steps", num(l.ramp_steps), "steps");
  }
  t += "\n[solver]\n";
  const auto& v = c.solver;
  line("kind", str(v.kind), "");
  if (v.kind == "quasistatic") {
    line("tolerance", num(v.tolerance), "relative residual of every increment");
    line("max_increment", num(v.max_increment), l.kind == "displacement" ? "m" : "traction factor");
    line("min_increment", num(v.min_increment), l.kind == "displacement" ? "m" : "traction factor");
    line("max_iterations", std::to_string(v.max_iterations), "per attempt of an increment");
    line("max_broken_share", num(v.max_broken_share), "of the intact bonds, per increment");
  } else {
    line("steps", std::to_string(v.steps), "");
    line("dt", num(v.dt), v.kind == "adr" ? "pseudo time step" : "s");
  }
  if (v.kind == "adr") {
    line("iterations_per_step", std::to_string(v.iterations_per_step), "");
    line("tolerance", num(v.tolerance), "relative residual, 0 = fixed iterations");
  }
  line("surface_correction", v.surface_correction ? "true" : "false", "");
  t += "\n[output]\n";
  line("every", std::to_string(c.output.every), "steps");
  std::string fields;
  for (const auto& f : c.output.fields) fields += (fields.empty() ? "" : ", ") + str(f);
  line("fields", "[" + fields + "]", "");
  for (const auto& f : c.flaws) {
    t += "\n[[flaw]]\n";
    line("kind", str(f.kind), "");
    if (f.kind == "polyline") {
      std::string pts;
      for (const auto& p : f.points) pts += (pts.empty() ? "" : ", ") + point(p);
      line("points", "[" + pts + "]", "m");
    } else {
      line("center", point(f.center), "m");
      line("length", num(f.length), "m");
      line("angle_deg", num(f.angle_deg), "deg");
    }
    line("width", num(f.width), "m");
  }
  return t;
}

Case default_case() {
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
  return parse_case(text, "");
}

}  // namespace pdp
