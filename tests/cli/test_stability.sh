#!/usr/bin/env bash
# End-to-end checks of `pdpipe stability` on a small specimen: explicit steps up to the stable
# one keep the energy balance, a step above it is refused; a perturbation ensemble of 2 seeds
# reports its spread (and --perturb is refused with --resume); a mesh case runs with each solver kind without a non-finite value.
# Usage: test_stability.sh PDPIPE SOURCE_DIR
set -euo pipefail
pdpipe=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
export OMP_NUM_THREADS=1

sed -e 's/^width = 0.08 .*/width = 0.02/' -e 's/^height = 0.16 .*/height = 0.04/' \
    -e 's/^steps = .*/steps = 400/' -e 's/^rate = .*/rate = -4e-7/' -e 's/^name = .*/name = "stab-small"/' \
    "$src/cases/paper/4.1-intact-compression-coarse.toml" > "$work/small.toml"
"$pdpipe" stability "$work/small.toml" -o "$work/st" --fractions 0.5,1.0,1.05 --steps 200 --seeds 2 \
  --cases "$src/tests/data/disc-traction.toml" > "$work/out.txt" 2> "$work/err.txt" \
  || fail "stability failed: $(cat "$work/out.txt" "$work/err.txt")"
grep -q '^0.5,.*,200,.*,0,ok$' "$work/st/explicit_dt.csv" || fail "$(cat "$work/st/explicit_dt.csv")"
grep -q '^1,.*,200,.*,0,ok$' "$work/st/explicit_dt.csv" || fail "$(cat "$work/st/explicit_dt.csv")"
grep -q '^1.05,.*refused (as it must be)$' "$work/st/explicit_dt.csv" || fail "$(cat "$work/st/explicit_dt.csv")"
[ "$(grep -c '^[0-9]' "$work/st/ensemble.csv")" -eq 3 ] || fail "$(cat "$work/st/ensemble.csv")"
grep -q '^# spread over 3 runs' "$work/st/ensemble.csv" || fail "$(cat "$work/st/ensemble.csv")"
grep -q '"seed": 2' "$work/st/seed2/summary.json" || fail "seed 2 not recorded in its summary"
[ "$(grep -c ',"ok"$' "$work/st/finite.csv")" -eq 2 ] || fail "$(cat "$work/st/finite.csv")"
# The perturbation is not in case.toml: --resume with it is refused rather than mixing bodies.
if "$pdpipe" run --resume "$work/st/seed2" --perturb 1e-12 --seed 2 2> "$work/err5.txt"; then
  fail "--resume with --perturb accepted"
fi
grep -q -- '--perturb does not combine with --resume' "$work/err5.txt" || fail "$(cat "$work/err5.txt")"
echo "ok"
