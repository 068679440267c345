#include "app/case_body.hpp"

#include "core/comm.hpp"
#include "core/strip.hpp"
#include "io/case_toml.hpp"

namespace pdp::app {

CaseBody build_case_body(const Case& kase) {
  return build_case_body(kase, [](const CaseGeometry&) {});
}

CaseBody build_case_body(const Case& kase, const std::function<void(const CaseGeometry&)>& check) {
  try {
    CaseBody cb{case_geometry(kase), Body{}};
    check(cb.geometry);
    cb.body = build_body(kase, cb.geometry.specimen, cb.geometry.flaws);
    return cb;
  } catch (const CaseError& e) {
    throw case_file_error(kase, e);
  }
}

CaseBody build_case_strip(const Case& kase, const std::function<void(const CaseGeometry&)>& check,
                          int rank, int ranks) {
  try {
    CaseBody cb{case_geometry(kase), Body{}};
    check(cb.geometry);
    const auto& [specimen, flaws] = cb.geometry;
    std::optional<Body> strip = build_strip(kase, specimen, flaws, rank, ranks);
    const Strip split{rank, ranks};
    if (comm::any(split, !strip.has_value())) {  // all ranks the same way (prebroken's sum)
      cb.body = cut_strip(build_body(kase, specimen, flaws), rank, ranks);
      return cb;
    }
    strip->prebroken = comm::sum(split, strip->prebroken);  // each counted its own rows
    cb.body = std::move(*strip);
    return cb;
  } catch (const CaseError& e) {
    throw case_file_error(kase, e);
  }
}

}  // namespace pdp::app
