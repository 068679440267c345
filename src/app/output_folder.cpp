#include "app/output_folder.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

#include <fmt/format.h>

#include "io/run_format.hpp"

namespace pdp::app {

namespace fs = std::filesystem;

namespace {

// True when `a` is `b` or a folder above it (both canonical).
bool is_same_or_above(const fs::path& a, const fs::path& b) {
  auto [ia, ib] = std::mismatch(a.begin(), a.end(), b.begin(), b.end());
  return ia == a.end();
}

// Why `dir` must never be replaced, or empty when it may be.
std::string protected_reason(const fs::path& dir) {
  const fs::path d = fs::canonical(dir);
  if (d == d.root_path()) return "the root folder";
  if (const char* home = std::getenv("HOME"); home && *home) {
    std::error_code ec;
    const fs::path h = fs::canonical(home, ec);
    if (!ec && d == h) return "your home folder";
    if (!ec && is_same_or_above(d, h)) return "a folder above your home folder";
  }
  const fs::path cwd = fs::canonical(fs::current_path());
  if (d == cwd) return "the current folder";
  if (is_same_or_above(d, cwd)) return "a folder above the current folder";
  return {};
}

}  // namespace

void refuse_protected_folder(const fs::path& dir) {
  if (const std::string why = protected_reason(dir); !why.empty())
    throw std::runtime_error(
        fmt::format("{} is {}: pdpipe never replaces it; choose another output folder with -o",
                    dir.string(), why));
}

void claim_output_folder(const fs::path& dir, bool force) {
  if (!fs::exists(dir)) return;
  if (!fs::is_directory(dir))
    throw std::runtime_error(fmt::format(
        "{} is a file, not a folder: choose another output folder with -o", dir.string()));
  if (fs::is_empty(dir)) return;
  refuse_protected_folder(dir);
  if (!run_format::is_run_folder(dir))
    throw std::runtime_error(
        fmt::format("{} is not empty and is not a pdpipe run folder (it has no {}): not replacing "
                    "it, even with "
                    "--force; choose another output folder with -o",
                    dir.string(), run_format::kMarker));
  if (!force)
    throw std::runtime_error(fmt::format(
        "{} already holds a run; use --force to replace it, --resume to continue it, or -o to "
        "choose another folder",
        dir.string()));
  fs::remove_all(dir);
}

}  // namespace pdp::app
