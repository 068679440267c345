#!/usr/bin/env bash
# `pdpipe --version` names CMake's project version and the commit it was built from, and a run's
# summary.json records both. Usage: test_version.sh PDPIPE VERSION SOURCE_DIR
set -euo pipefail
pdpipe=$1
version=$2
src=$3
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

out=$("$pdpipe" --version)
[[ $out =~ ^pdpipe\ ([0-9.]+)\ \(commit\ ([0-9a-f]{12}(-dirty)?|unknown)\)$ ]] ||
  fail "--version printed: $out"
[ "${BASH_REMATCH[1]}" = "$version" ] || fail "--version says ${BASH_REMATCH[1]}, CMake says $version"
commit=${BASH_REMATCH[2]}
# The build saw this checkout; a copy without .git says "unknown" (cmake/version_info.cmake).
if git -C "$src" rev-parse --show-toplevel > /dev/null 2>&1 &&
   [ "$(cd "$(git -C "$src" rev-parse --show-toplevel)" && pwd -P)" = "$(cd "$src" && pwd -P)" ]; then
  head=$(git -C "$src" rev-parse --short=12 HEAD)
  [ "${commit%-dirty}" = "$head" ] || fail "--version names commit $commit, the checkout is at $head"
else
  [ "$commit" = unknown ] || fail "no git checkout, yet --version names commit $commit"
fi

# A run of a few steps: summary.json carries the same two values.
sed -e 's/^width = 0.08 .*/width = 0.01/' -e 's/^height = 0.16 .*/height = 0.02/' \
    -e 's/^steps = .*/steps = 10/' -e 's/^every = .*/every = 10/' \
    "$src/cases/paper/4.1-intact-compression-coarse.toml" > "$work/few.toml"
OMP_NUM_THREADS=1 "$pdpipe" run "$work/few.toml" -o "$work/run" --no-render --quiet
grep -q "\"pdpipe_version\": \"$version\"" "$work/run/summary.json" || fail "summary.json lacks pdpipe_version $version"
grep -q "\"git_commit\": \"$commit\"" "$work/run/summary.json" || fail "summary.json lacks git_commit $commit"
echo "version: ok ($out)"
