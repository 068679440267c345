#include "app/version.hpp"

#include "app/version_info.hpp"  // generated in the build folder (cmake/version_info.cmake)

namespace pdp::app {

const char* pdpipe_version() { return PDP_VERSION; }
const char* git_commit() { return PDP_GIT_COMMIT; }

}  // namespace pdp::app
