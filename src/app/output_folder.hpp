// The folder a new run writes into: what --force may replace. pdpipe replaces only a folder it
// made itself (its marker, run_format::kMarker, is there) and never the root, the home folder,
// the current folder or a folder above it.
#pragma once

#include <filesystem>

namespace pdp::app {

// Leaves `dir` absent or empty, ready for a new run; throws with the reason when it may not be
// used (a file, a folder of something else, a protected folder, or a run without --force).
void claim_output_folder(const std::filesystem::path& dir, bool force);
// Throws when `dir` is the root, the home folder, the current folder or a folder above it:
// folders never to be replaced, whatever they hold.
void refuse_protected_folder(const std::filesystem::path& dir);

}  // namespace pdp::app
