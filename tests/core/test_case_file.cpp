// Case files: a malformed one is refused with the file, the key and what is allowed.
#include <gtest/gtest.h>

#include <string>

#include "core/build_body.hpp"
#include "io/case_toml.hpp"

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

// Every shipped case loads, validates and has valid geometry (flaws inside, not touching).
TEST(ShippedCases, AllLoadAndTheirGeometryIsValid) {
  int files = 0, with_flaws = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(PDP_SOURCE_DIR "/cases")) {
    if (e.path().extension() != ".toml") continue;
    Case c;
    ASSERT_NO_THROW(c = load_case(e.path())) << e.path();
    ASSERT_NO_THROW(case_geometry(c)) << e.path();
    with_flaws += !c.flaws.empty();
    ++files;
  }
  EXPECT_GE(files, 18);        // 4 of 3, 2 of 4.1, 7 of 4.2, 4 of 4.3, 2 verification
  EXPECT_EQ(with_flaws, 16);   // every case of 3, 4.2 and 4.3, and disc-mesh
}

}  // namespace pdp
