// The folder a new run or study writes into: what --force may replace. pdpipe replaces only a
// folder it made itself (its marker, run_format::kMarker or kStudyMarker, is there) and never
// the root, the home folder, the current folder or a folder above it.
#pragma once

#include <filesystem>

namespace pdp::app {

enum class FolderKind { Run, Study };

// Leaves `dir` absent or empty, ready for a new run or study; throws with the reason when it
// may not be used (a file, a folder of something else, a protected folder, or a run without
// --force).
void claim_output_folder(const std::filesystem::path& dir, FolderKind kind, bool force);

}  // namespace pdp::app
