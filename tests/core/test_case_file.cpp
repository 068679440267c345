// Case files: a malformed one is refused with the file, the key and what is allowed.
#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "io/case_toml.hpp"
#include "io/study_file.hpp"
#include "model/build_body.hpp"

namespace pdp {
namespace {

std::string error_of(const std::string& text) {
  try {
    parse_case(text, "bad.toml");
  } catch (const CaseFileError& e) {
    return e.what();
  }
  return "";
}

void expect_has(const std::string& msg, const std::string& part) {
  EXPECT_NE(msg.find(part), std::string::npos) << "message: " << msg << "\nmissing: " << part;
}

}  // namespace

TEST(CaseFile, OutOfRangeValueNamesFileKeyAndRange) {
  const auto msg = error_of("[material]\nE = -5.0\n");
  expect_has(msg, "bad.toml");
  expect_has(msg, "material.E");
  expect_has(msg, "must be in (1000, 1e+13] Pa");
  expect_has(msg, "-5");
}

TEST(CaseFile, UnknownKeyIsRefusedWithTheKnownOnes) {
  const auto msg = error_of("[grid]\ndx = 1e-3\nmm = 4\n");
  expect_has(msg, "grid.mm");
  expect_has(msg, "unknown key");
  expect_has(msg, "dx");
  expect_has(msg, "m");
  expect_has(error_of("[gird]\ndx = 1e-3\n"), "gird: unknown key");
}

TEST(CaseFile, WrongTypeAndBadChoice) {
  expect_has(error_of("[grid]\nm = 4.5\n"), "grid.m: must be an integer in [1, 10], got a float");
  expect_has(error_of("[solver]\nkind = \"implicit\"\n"), "must be one of \"adr\", \"explicit\"");
  expect_has(error_of("[material]\nE = \"13 GPa\"\n"), "material.E: must be a number");
  expect_has(error_of("[material]\nmodel = \"rock\"\ngamma_t = 1.2\n"), "material.gamma_t");
  expect_has(error_of("[[flaw]]\nkind = \"straight\"\n"), "flaw[0].length: is required");
  expect_has(error_of("[solver]\nprecision = \"fp16\"\n"),
             "bad.toml: solver.precision: must be one of \"fp64\", \"fp32\", got \"fp16\"");
  expect_has(error_of("[solver]\nkind = \"quasistatic\"\nprecision = \"fp32\"\n"
                      "tolerance = 1e-5\n[loading]\nend = -1e-4\n"),
             "bad.toml: solver.tolerance: must be >= 0.0001 with solver.precision = \"fp32\" "
             "and solver.kind = \"quasistatic\"");
  EXPECT_NO_THROW(
      parse_case("[solver]\nkind = \"quasistatic\"\nprecision = \"fp32\"\n"
                 "[loading]\nend = -1e-4\n",
                 "ok.toml"));  // the default tolerance, 1e-4
}

TEST(CaseFile, SyntaxErrorGivesLineAndColumn) {
  expect_has(error_of("[grid]\ndx = = 1\n"), "bad.toml:2:");
}

TEST(CaseFile, ResolvedCaseReadsBackTheSame) {
  const Case a = load_case(PDP_SOURCE_DIR "/cases/verification/plate-tension.toml");
  const std::string text = to_toml(a);
  const Case b = parse_case(text, "resolved.toml");
  EXPECT_EQ(to_toml(b), text);
  EXPECT_EQ(b.material.E, a.material.E);
  EXPECT_EQ(b.grid.dx, a.grid.dx);
  EXPECT_EQ(b.loading.sigma_x, a.loading.sigma_x);
  EXPECT_EQ(b.output.fields, a.output.fields);
}

TEST(CaseFile, DefaultCaseIsValid) {
  const Case c = default_case();
  EXPECT_EQ(c.material.model, MaterialModel::Rock);
  EXPECT_EQ(c.solver.kind, SolverKind::Adr);
}

}  // namespace pdp

namespace pdp {

// Every shipped case, and every variant of a shipped study, loads, validates and has valid
// geometry (flaws inside, not touching).
TEST(ShippedCases, AllLoadAndTheirGeometryIsValid) {
  int files = 0, with_flaws = 0, variants = 0, variants_with_flaws = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(PDP_SOURCE_DIR "/cases")) {
    if (e.path().extension() != ".toml") continue;
    if (e.path().string().ends_with(".study.toml")) {
      Study s;
      ASSERT_NO_THROW(s = load_study(e.path())) << e.path();
      for (const auto& v : s.variants) {
        ASSERT_NO_THROW(case_geometry(v.kase)) << e.path() << ": " << v.name;
        variants_with_flaws += !v.kase.flaws.empty();
        ++variants;
      }
      continue;
    }
    Case c;
    ASSERT_NO_THROW(c = load_case(e.path())) << e.path();
    ASSERT_NO_THROW(case_geometry(c)) << e.path();
    with_flaws += !c.flaws.empty();
    ++files;
  }
  EXPECT_GE(files, 9);                 // the bases of 3, 4.2, 4.3; 3 of 4.1; 2 verification; 4.2 qs
  EXPECT_EQ(with_flaws, 5);            // the bases of 3, 4.2 and 4.3, disc-mesh, 4.2 alpha 45 qs
  EXPECT_GE(variants, 15);             // 4 of 3, 7 of 4.2, 4 of 4.3, the §4.1 open choices
  EXPECT_EQ(variants_with_flaws, 15);  // every variant of 3, 4.2 and 4.3
}

}  // namespace pdp

namespace pdp {
namespace {

std::string set_error(const std::string& text, const std::vector<std::string>& sets) {
  try {
    parse_case(text, "base.toml", sets);
  } catch (const CaseFileError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// Every shipped case, written back as its resolved case, reads back as the same Case.
TEST(CaseFile, EveryShippedCaseRoundTripsExactly) {
  for (const auto& e : std::filesystem::recursive_directory_iterator(PDP_SOURCE_DIR "/cases")) {
    if (e.path().extension() != ".toml") continue;
    if (e.path().string().ends_with(".study.toml")) continue;  // studies: tests/io
    const Case a = load_case(e.path());
    Case b = parse_case(to_toml(a), e.path());  // same folder: a gmsh outline resolves alike
    EXPECT_EQ(b, a) << e.path();
    EXPECT_EQ(to_toml(b), to_toml(a)) << e.path();
  }
}

// Rules between keys are checked after defaults are filled in: a file that loads writes a
// case.toml that loads too (before, a default dx above a quarter of a small specimen passed
// and the written case was refused on --resume).
TEST(CaseFile, RulesHoldForDefaultsToo) {
  expect_has(
      error_of("[specimen]\nwidth = 0.001\nheight = 0.002\n"),
      "grid.dx: must be <= 0.00025 m (a quarter of the specimen's smaller side), got 0.0005");
  expect_has(error_of("[grid]\ndx = 1e-6\n[loading]\nrate = -2e-6\n"),
             "loading.rate: must be within +-1e-06");
  expect_has(error_of("[loading]\nrate = -2e-6\n[grid]\ndx = 1e-6\n"), "loading.rate");
  // Traction loading does not use the rate, so it is not held to dx.
  EXPECT_NO_THROW(
      parse_case("[grid]\ndx = 1e-6\n[specimen]\nwidth = 1e-4\nheight = 1e-4\n"
                 "[loading]\nkind = \"traction\"\nrate = -2e-6\n",
                 "ok.toml"));
  for (const char* text : {"[specimen]\nwidth = 0.004\nheight = 0.004\n[grid]\ndx = 1e-3\n",
                           "[grid]\ndx = 1e-6\n[specimen]\nwidth = 1e-5\nheight = 1e-5\n",
                           "[solver]\nkind = \"explicit\"\n", "[grid]\nkind = \"mesh\"\n"}) {
    Case c;
    try {
      c = parse_case(text, "t.toml");
    } catch (const CaseFileError&) {
      continue;  // refused up front: fine
    }
    EXPECT_NO_THROW(parse_case(to_toml(c), "t.toml")) << text;
  }
}

TEST(CaseFile, SetOverridesAreValidatedAndNamed) {
  const std::string base = "[material]\nmodel = \"rock\"\n";
  const Case c =
      parse_case(base, "base.toml",
                 {"grid.dx=2e-3", "material.model=pmb", "solver.kind=\"explicit\"", "name=over"});
  EXPECT_EQ(c.grid.dx, 2e-3);
  EXPECT_EQ(c.material.model, MaterialModel::Pmb);
  EXPECT_EQ(c.solver.kind, SolverKind::Explicit);
  EXPECT_EQ(c.solver.dt, 0.0);  // the explicit default, filled in after the override
  EXPECT_EQ(c.name, "over");
  auto msg = set_error(base, {"material.E=-5"});
  expect_has(msg, "base.toml: --set material.E=-5: material.E: must be in (1000, 1e+13] Pa");
  expect_has(set_error(base, {"grid.m=4.5"}), "--set grid.m=4.5: grid.m: must be an integer");
  expect_has(set_error(base, {"grid.kind=hex"}), "--set grid.kind=hex: grid.kind: must be one of");
  expect_has(set_error(base, {"material.E=abc"}), "material.E: must be a number");
  expect_has(set_error(base, {"grid.dx=0.05"}), "--set grid.dx=0.05: grid.dx: must be <= 0.02");
  expect_has(set_error(base, {"grid.mm=3"}), "--set grid.mm=3: grid.mm: unknown key");
  expect_has(set_error(base, {"flaw.length=3"}),
             "a [[flaw]] key is set as flaw[I].KEY (I from 0 in the file's order)");
  expect_has(set_error(base, {"material.E"}), "--set material.E: expected KEY=VALUE");
  // The last --set of a key wins; the resolved case keeps it.
  const Case d = parse_case(base, "base.toml", {"grid.m=2", "grid.m=3"});
  EXPECT_EQ(d.grid.m, 3);
  EXPECT_EQ(parse_case(to_toml(d), "again.toml").grid.m, 3);
}

// The keys of the I-th [[flaw]] are set as flaw[I].KEY and checked like the file's (before,
// no flaw key could be set from the command line).
TEST(CaseFile, SetOverridesReachIndexedFlawKeys) {
  const std::string base =
      "[[flaw]]\nkind = \"straight\"\nlength = 0.01\nangle_deg = 10.0\n"
      "[[flaw]]\nkind = \"straight\"\ncenter = [0.0, 0.02]\nlength = 0.01\n";
  const Case c = parse_case(base, "base.toml",
                            {"flaw[1].angle_deg=30", "flaw[0].center=[0.0, -0.02]",
                             "flaw[0].kind=sinusoid", "flaw[0].width=0.002"});
  ASSERT_EQ(c.flaws.size(), 2u);
  EXPECT_EQ(c.flaws[0].angle_deg, 10.0);
  EXPECT_EQ(c.flaws[1].angle_deg, 30.0);
  EXPECT_EQ(c.flaws[0].center, (std::array<double, 2>{0.0, -0.02}));
  EXPECT_EQ(c.flaws[0].kind, FlawKind::Sinusoid);
  EXPECT_EQ(c.flaws[0].width, 0.002);
  expect_has(set_error(base, {"flaw[0].angle_deg=400"}),
             "base.toml: --set flaw[0].angle_deg=400: flaw[0].angle_deg: must be in [-360, 360] "
             "deg, got 400");
  expect_has(set_error(base, {"flaw[2].length=0.01"}),
             "--set flaw[2].length=0.01: flaw[2].length: the case has 2 [[flaw]] (flaw[0] .. "
             "flaw[1]); --set changes them, it cannot add one");
  expect_has(set_error("[grid]\nm = 3\n", {"flaw[0].length=0.01"}), "the case has no [[flaw]]");
  expect_has(set_error(base, {"flaw[0].lenght=0.01"}),
             "flaw[0].lenght: unknown key; a [[flaw]] takes: kind, center, length");
  expect_has(set_error(base, {"flaw[0].points=[[0, 0], [0.01, 0]]"}),
             "flaw[0].points: not a key of its kind");
  expect_has(set_error(base, {"flaw[0].length=\"long\""}), "flaw[0].length: must be a number");
}

}  // namespace pdp

namespace pdp {

// The corpus of malformed case files (tests/data/bad-cases/README.md): each is refused with a
// CaseFileError that names the file and says what its first line expects; none crashes or
// throws anything else.
TEST(CaseFile, MalformedCorpusIsRefused) {
  int files = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(PDP_SOURCE_DIR "/tests/data/bad-cases")) {
    if (e.path().extension() != ".toml") continue;
    ++files;
    std::ifstream in(e.path());
    std::string first;
    std::getline(in, first);
    const std::string tag = "# expect: ";
    const std::string expect =
        first.rfind(tag, 0) == 0 ? first.substr(tag.size()) : "holds no keys";
    try {
      load_case(e.path());
      ADD_FAILURE() << e.path() << " was accepted";
    } catch (const CaseFileError& err) {
      const std::string msg = err.what();
      expect_has(msg, e.path().filename().string());
      expect_has(msg, expect);
    } catch (const std::exception& other) {
      ADD_FAILURE() << e.path() << " threw something other than CaseFileError: " << other.what();
    }
  }
  EXPECT_GE(files, 60);
}

}  // namespace pdp
