#include "app/case_body.hpp"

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

}  // namespace pdp::app
