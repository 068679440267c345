// The resolved description of one simulation: every value a case file can set, with its
// default already filled in. Loading and validation live in io/case_toml.*; nothing here
// parses or checks, so the solver and geometry can use this without TOML.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

namespace pdp {

// Specimen outline. The rectangle occupies [-width/2, width/2] x [-height/2, height/2] (m).
// `geo` names a gmsh .geo/.msh outline instead (then width/height are its bounding box).
struct SpecimenSpec {
  double width = 0.08;     // m
  double height = 0.16;    // m
  double thickness = 1.0;  // m
  std::string geo;         // path relative to the case file; empty = rectangle
};

struct GridSpec {
  std::string kind = "uniform";  // "uniform" (cell centres, stencil) or "mesh" (gmsh centroids)
  double dx = 0.5e-3;            // m
  int m = 4;                     // horizon = m * dx
};

struct MaterialSpec {
  std::string model = "pmb";  // "pmb" or "rock"
  double E = 13.94e9;         // Pa
  double nu = 1.0 / 3.0;      // -
  double density = 2449.0;    // kg/m^3
  // PMB (MODEL.md 3.1)
  double s0 = 1e-3;  // critical stretch, -
  // Rock-like law (MODEL.md 3.2)
  double ft = 10e6;      // Pa, uniaxial tensile strength
  double fc = 117.4e6;   // Pa, uniaxial compressive strength (positive)
  double gamma_t = 0.8;  // s1t = gamma_t * s2t
  double beta_t = 7.0;   // st  = beta_t  * s2t
  double gamma_c = 0.8;
  double beta_c = 7.0;
  std::string history = "irreversible";  // or "elastic"
};

struct LoadingSpec {
  std::string kind = "displacement";  // "displacement" (boundary layers) or "traction"
  double rate = -5e-8;                // m per step (ADR) or m/s (explicit); < 0 compresses
  int layers = 3;                     // rows of virtual boundary points top and bottom
  std::string lateral = "free";       // layer x displacement: "free" or "fixed"
  double sigma_x = 0.0;               // Pa, traction on left/right edges, tension positive
  double sigma_y = 0.0;               // Pa, traction on top/bottom edges
  double ramp_steps = 0;              // traction ramps linearly over this many steps (0 = at once)
  // Quasi-static solver: the final load level, the signed displacement of each layer (m,
  // < 0 compresses) for displacement loading; traction loading ends at sigma_x/sigma_y.
  double end = -6e-4;
};

// Defaults of the quasi-static solver (cases/README.md says how they were chosen).
inline constexpr double kQuasiStaticTolerance = 1e-4;
inline constexpr int kQuasiStaticIncrements = 50;  // max_increment = |end| / this by default

struct SolverSpec {
  std::string kind = "adr";      // "adr", "explicit" or "quasistatic"
  int steps = 20000;             // load steps
  double dt = 1.0;  // ADR pseudo step (-) or explicit time step (s); explicit 0 = 0.8 x stable
  int iterations_per_step = 1;   // ADR iterations per load increment (upper bound with tolerance)
  double tolerance = 0.0;        // ADR: stop iterating an increment when |F|/|F_ref| < tolerance
  // Quasi-static solver: increments of the load level (m, or of the traction factor 0..1),
  // iterations per attempt, and the share of intact bonds one increment may break.
  double max_increment = 0;      // 0: |end| / kQuasiStaticIncrements
  double min_increment = 0;      // 0: max_increment / 256
  int max_iterations = 20000;
  double max_broken_share = 1e-3;
  bool surface_correction = true;
};

struct OutputSpec {
  int every = 500;  // write a frame every this many steps (0: final frame only)
  std::vector<std::string> fields = {"damage", "strain_energy_density", "displacement"};
  bool has(const std::string& f) const {
    for (const auto& x : fields)
      if (x == f) return true;
    return false;
  }
};

// One pre-existing flaw (MODEL.md 8). Coordinates from the specimen centre, metres.
struct FlawSpec {
  std::string kind = "straight";  // "straight", "sinusoid" or "polyline"
  std::array<double, 2> center = {0.0, 0.0};
  double length = 0.0;
  double angle_deg = 0.0;  // from the x axis, counter-clockwise
  double width = 0.0;      // 0 = a cut with no thickness
  std::vector<std::array<double, 2>> points;  // polyline vertices
};

struct Case {
  std::string name = "default";
  std::filesystem::path source;  // the file it came from (empty for the built-in default)
  SpecimenSpec specimen;
  GridSpec grid;
  MaterialSpec material;
  LoadingSpec loading;
  SolverSpec solver;
  OutputSpec output;
  std::vector<FlawSpec> flaws;

  double horizon() const { return grid.m * grid.dx; }
};

}  // namespace pdp
