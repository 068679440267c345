#!/usr/bin/env bash
# End-to-end checks of how `pdpipe run` takes its case: refusals of files with no keys,
# --default, --set overrides, and a run loaded far past failure.
# Usage: test_case_cli.sh PDPIPE SOURCE_DIR
set -euo pipefail
pdpipe=$1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
export OMP_NUM_THREADS=1

refused() {  # refused NAME EXPECTED ARGS...: the run fails, says EXPECTED, leaves no folder
  local name=$1 expect=$2
  shift 2
  if "$pdpipe" run "$@" -o "$work/out-$name" --no-render --quiet 2> "$work/err.txt"; then
    fail "$name: ran"
  fi
  grep -qF -- "$expect" "$work/err.txt" || fail "$name: unclear message: $(cat "$work/err.txt")"
  [ ! -e "$work/out-$name" ] || fail "$name: a refused case left a run folder"
}

# Files with no keys are not the built-in case in disguise.
: > "$work/empty.toml"
printf '# only a comment\n\n   # another\n' > "$work/comments.toml"
mkdir -p "$work/folder"
refused empty "empty.toml: holds no keys" "$work/empty.toml"
grep -qF "pdpipe run --default" "$work/err.txt" || fail "the refusal should point to --default"
refused comments "comments.toml: holds no keys" "$work/comments.toml"
refused folder "is a folder, not a case file" "$work/folder"
refused default-and-file "--default runs the built-in case" --default "$work/comments.toml"

# --default runs the built-in case; --set changes it, and case.toml records the change.
"$pdpipe" run --default --set solver.steps=2 --set output.every=0 --set output.fields='["damage"]' \
  -o "$work/default" --no-render --quiet
grep -q '^name = "default-intact-compression-coarse"' "$work/default/case.toml" || fail "--default ran another case"
grep -q '^steps = 2$' "$work/default/case.toml" || fail "--set solver.steps=2 is not in case.toml"
grep -q '^fields = \["damage"\]$' "$work/default/case.toml" || fail "--set output.fields is not in case.toml"
refused set-range "--set material.E=-5: material.E: must be in (1000, 1e+13] Pa, got -5" \
  --default --set material.E=-5
refused set-unknown "--set grid.mm=2: grid.mm: unknown key" --default --set grid.mm=2
if "$pdpipe" run --resume "$work/default" --set solver.steps=3 --no-render --quiet 2> "$work/err.txt"; then
  fail "--resume with --set ran"
fi
grep -qF -- "--set does not combine with --resume" "$work/err.txt" || fail "unclear: $(cat "$work/err.txt")"

# A plate pulled far above its strength breaks; the run ends there instead of reporting
# strains of whole pieces flying apart as a finished test, and its peak is in tension.
cat > "$work/pull.toml" <<'CASE'
name = "pull"
[specimen]
width = 0.02
height = 0.02
[grid]
dx = 1e-3
m = 3
[material]
s0 = 1e-3
E = 10e9
[loading]
kind = "traction"
sigma_y = 40e6
[solver]
steps = 3000
[output]
every = 0
fields = ["damage"]
CASE
"$pdpipe" run "$work/pull.toml" -o "$work/pull" --no-render --quiet 2> "$work/err.txt"
grep -q '"status": "ended past failure: the axial strain' "$work/pull/summary.json" || fail "pull: $(grep status "$work/pull/summary.json")"
grep -q "warning: run ended early" "$work/err.txt" || fail "no warning for a run past failure"
grep -q '"load_sense": "tension"' "$work/pull/summary.json" || fail "pull: load_sense"
grep -q '"peak_stress_MPa": -40' "$work/pull/summary.json" || fail "pull: the tension peak: $(grep peak_stress "$work/pull/summary.json")"
[ -s "$work/pull/frames/frame_$(printf %06d "$(tail -n 1 "$work/pull/response.csv" | cut -d, -f1)").vtu" ] || fail "no frame at the step the run ended"

echo "case CLI: all passed"
