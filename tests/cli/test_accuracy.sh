#!/usr/bin/env bash
# End-to-end checks of `pdpipe accuracy` on a small intact compression: accuracy.csv has one row
# per setting (reference, its neighbour at twice the rate, the other rates, the --setting ones)
# with the reference's errors 0; a --setting on another grid, or ending at another load, is
# compared without its damage map;
# the Pareto plots are written; a rerun reuses the finished runs; a bad value or unknown key is refused;
# a setting can be the reference (--reference), judged by the first --setting.
# Usage: test_accuracy.sh PDPIPE SOURCE_DIR
set -euo pipefail
pdpipe=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

# 20 x 40 mm, loaded to 1.5e-4 m (past the peak): 1500 steps at 1e-7 m per step.
sed -e 's/^width = 0.08 .*/width = 0.02/' -e 's/^height = 0.16 .*/height = 0.04/' \
    -e 's/^steps = .*/steps = 3000/' -e 's/^name = .*/name = "acc-small"/' \
    "$src/cases/paper/4.1-intact-compression-coarse.toml" > "$work/small.toml"
args=(--rates 4e-7,1e-7 --setting "iter2:solver.iterations_per_step=2,loading.rate=-4e-7"
      --setting "coarse:grid.dx=2e-3,grid.m=2" --threads 1)
"$pdpipe" accuracy "$work/small.toml" -o "$work/acc" "${args[@]}" > "$work/out.txt" 2> "$work/err.txt" \
  || fail "accuracy failed: $(cat "$work/err.txt")"
csv=$work/acc/accuracy.csv
[ "$(wc -l < "$csv")" -eq 6 ] || fail "expected a header and 5 rows: $(cat "$csv")"
cut -d, -f1 "$csv" | tr '\n' ' ' | grep -qx 'label adr-rate1e-07-reference adr-rate2e-07 adr-rate4e-07 iter2 coarse ' \
  || fail "rows: $(cut -d, -f1 "$csv" | tr '\n' ' ')"
# The reference against itself: every error 0.
grep -q '^adr-rate1e-07-reference,adr,1e-07,1500,[0-9]*,[0-9.]*,[0-9.]*,[0-9.e-]*,0,0,0,0,$' "$csv" \
  || fail "reference row: $(grep reference "$csv")"
grep -q '^adr-rate2e-07,adr,2e-07,750,' "$csv" || fail "the neighbour loads to the same end: $(sed -n 3p "$csv")"
grep -q '^iter2,adr,4e-07,375,750,' "$csv" || fail "iter2: 375 steps of 2 force evaluations: $(grep iter2 "$csv")"
grep -q '^coarse,.*,,other points than the reference' "$csv" || fail "coarse grid: $(grep coarse "$csv")"
# Coarser rates are farther from the reference (curve error, column 11).
e2=$(awk -F, '$1=="adr-rate2e-07"{print $11}' "$csv"); e4=$(awk -F, '$1=="adr-rate4e-07"{print $11}' "$csv")
awk -v a="$e2" -v b="$e4" 'BEGIN{exit !(a > 0 && b > a)}' || fail "curve errors 2e-7: $e2, 4e-7: $e4"
grep -q 'judged by its neighbour adr-rate2e-07' "$work/acc/reference.txt" || fail "$(cat "$work/acc/reference.txt")"
for png in pareto_curve pareto_peak; do
  [ -s "$work/acc/$png.png" ] || fail "no $png.png"
done
# A rerun reuses every finished run and gives the same table (wall times from the runs).
cp "$csv" "$work/first.csv"
"$pdpipe" accuracy "$work/small.toml" -o "$work/acc" "${args[@]}" --no-plot > /dev/null 2> "$work/err2.txt"
[ "$(grep -c 'done before, reused' "$work/err2.txt")" -eq 5 ] || fail "rerun: $(cat "$work/err2.txt")"
cmp -s "$csv" "$work/first.csv" || fail "rerun table differs: $(diff "$csv" "$work/first.csv")"
# Settings go through the case's key table (`pdpipe run --set`): a value out of its range and an
# unknown key are refused, naming the setting and the key.
if "$pdpipe" accuracy "$work/small.toml" -o "$work/bad" --setting "x:material.E=1" 2> "$work/err3.txt"; then
  fail "material.E = 1 Pa accepted"
fi
grep -q 'setting x: .*--set material.E=1: material.E: must be in' "$work/err3.txt" || fail "$(cat "$work/err3.txt")"
if "$pdpipe" accuracy "$work/small.toml" -o "$work/bad" --setting "y:solver.speed=2" 2> "$work/err4.txt"; then
  fail "unknown key accepted"
fi
grep -q 'setting y: .*solver.speed: unknown key' "$work/err4.txt" || fail "$(cat "$work/err4.txt")"
# A setting as the reference (the quasi-static solver at a tight tolerance), judged by the
# first --setting; the rates follow. Loaded to 5e-5 m, before any bond softens: cheap.
qs="solver.kind=quasistatic,loading.end=-5e-5,solver.max_increment=1e-5,solver.min_increment=1e-6"
"$pdpipe" accuracy "$work/small.toml" -o "$work/accqs" --rates 4e-7 --threads 1 --no-plot \
  --past-peak 0 --reference "qsref:$qs,solver.tolerance=1e-6" --setting "qs:$qs,solver.tolerance=1e-4" \
  > /dev/null 2> "$work/err5.txt" || fail "accuracy --reference failed: $(cat "$work/err5.txt")"
csv=$work/accqs/accuracy.csv
cut -d, -f1 "$csv" | tr '\n' ' ' | grep -qx 'label qsref qs adr-rate4e-07 ' \
  || fail "rows with --reference: $(cut -d, -f1 "$csv" | tr '\n' ' ')"
grep -q '^qsref,quasistatic,.*,0,0,0,0,$' "$csv" || fail "reference row: $(grep qsref "$csv")"
# The fixed scheme ends at 1.5e-4 m, the reference at 5e-5 m: final damage maps of two loads,
# not compared.
grep -q '^adr-rate4e-07,adr,.*,,ends at strain 0.0075 (the reference: 0.0025): damage not compared$' \
  "$csv" || fail "damage at another end load: $(grep adr-rate4e-07 "$csv")"
grep -q 'reference: qsref (quasistatic, tolerance 1e-06, increments up to 1e-05). .*judged by its neighbour qs:' \
  "$work/accqs/reference.txt" || fail "$(cat "$work/accqs/reference.txt")"
if "$pdpipe" accuracy "$work/small.toml" -o "$work/bad" --reference "qsref:$qs" 2> "$work/err6.txt"; then
  fail "--reference without a neighbour accepted"
fi
grep -q 'needs a --setting, its neighbour' "$work/err6.txt" || fail "$(cat "$work/err6.txt")"
echo "ok"
