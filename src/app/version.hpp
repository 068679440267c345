// The program's version (CMake's project()) and the git commit it was built from.
#pragma once

namespace pdp::app {

const char* pdpipe_version();  // "0.1.0"
const char* git_commit();  // 12 hex digits, "-dirty" appended for uncommitted edits; or "unknown"

}  // namespace pdp::app
