#!/usr/bin/env bash
# End-to-end checks of `pdpipe study`: --threads reaches every variant; SIGINT stops the study
# with exit 130 and no row for the stopped variant; running it again continues it (finished
# variants skipped, the stopped one resumed from its checkpoint) to the uninterrupted table.
# Usage: test_study.sh PDPIPE SOURCE_DIR
set -euo pipefail
pdpipe=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
export OMP_NUM_THREADS=1  # ctest runs tests side by side; --threads must override this

# Three variants of the coarse intact compression shrunk to 20 x 40 mm: about a second each.
sed -e 's/^width = 0.08 .*/width = 0.02/' -e 's/^height = 0.16 .*/height = 0.04/' \
    -e 's/^steps = .*/steps = 3000/' -e 's/^name = .*/name = "study-small"/' \
    "$src/cases/paper/4.1-intact-compression-coarse.toml" > "$work/small.toml"
variants=(--m 2 --horizons 0.004,0.003 --horizon 0.004 --ms 3)
table() { cut -d, -f1-8 "$1/convergence.csv"; }  # all but wall_s

# 1. --threads is what every variant runs with.
"$pdpipe" study "$work/small.toml" -o "$work/full" "${variants[@]}" --threads 2 > /dev/null 2>&1
[ "$(table "$work/full" | wc -l)" -eq 4 ] || fail "the study table should have 3 rows: $(cat "$work/full/convergence.csv")"
for s in "$work"/full/*/summary.json; do
  grep -q '"threads": 2,' "$s" || fail "$s: not run on the 2 threads asked for: $(grep threads "$s")"
done

# 2. SIGINT while the second variant runs: exit 130, the finished row kept, none for the
# stopped variant, whose checkpoint is left to continue from; no later variant started.
"$pdpipe" study "$work/small.toml" -o "$work/stopped" "${variants[@]}" --threads 1 > /dev/null 2> "$work/err.txt" &
pid=$!
for _ in $(seq 1 600); do
  [ "$(cat "$work/stopped/convergence.csv" 2> /dev/null | wc -l)" -ge 2 ] && break
  sleep 0.05
done
kill -INT "$pid"
rc=0; wait "$pid" || rc=$?
[ "$rc" -eq 130 ] || fail "a stopped study should exit 130, got $rc (did it finish before the signal?)"
[ "$(table "$work/stopped" | wc -l)" -eq 2 ] || fail "stopped study table: $(cat "$work/stopped/convergence.csv")"
[ "$(table "$work/stopped")" = "$(table "$work/full" | head -n 2)" ] || fail "the finished row differs from the uninterrupted study's"
[ -s "$work/stopped/study-small-m2-delta3mm/checkpoint.bin" ] || fail "the stopped variant left no checkpoint"
[ ! -e "$work/stopped/study-small-m3-delta4mm" ] || fail "a variant after the stop was started"
grep -q "stopped in study-small-m2-delta3mm" "$work/err.txt" || fail "no word of the stop: $(cat "$work/err.txt")"

# 3. The same command again continues the study: the finished variant is not run again, the
# stopped one resumes from its checkpoint, and the table is the uninterrupted study's.
cp "$work/stopped/study-small-m2-delta4mm/summary.json" "$work/first-summary.json"
"$pdpipe" study "$work/small.toml" -o "$work/stopped" "${variants[@]}" --threads 1 > /dev/null 2> "$work/err.txt" \
  || fail "continuing the study failed: $(cat "$work/err.txt")"
grep -q "study-small-m2-delta4mm done before, skipped" "$work/err.txt" || fail "finished variant not skipped: $(cat "$work/err.txt")"
grep -q "study-small-m2-delta3mm .*from its checkpoint" "$work/err.txt" || fail "stopped variant not resumed: $(cat "$work/err.txt")"
cmp -s "$work/first-summary.json" "$work/stopped/study-small-m2-delta4mm/summary.json" || fail "the finished variant was run again"
[ "$(table "$work/stopped")" = "$(table "$work/full")" ] || fail "continued study differs: $(cat "$work/stopped/convergence.csv")"
# --resume of a finished study runs nothing more.
"$pdpipe" study "$work/small.toml" -o "$work/stopped" "${variants[@]}" --resume > /dev/null 2>&1
[ "$(table "$work/stopped")" = "$(table "$work/full")" ] || fail "--resume of a finished study changed its table"

# 4. Refusals: --resume without a study; another case's study without --force.
if "$pdpipe" study "$work/small.toml" -o "$work/none" "${variants[@]}" --resume 2> "$work/err.txt"; then
  fail "--resume ran without a study to continue"
fi
grep -q "holds no study to resume" "$work/err.txt" || fail "unclear refusal: $(cat "$work/err.txt")"
sed 's/^E = .*/E = 20e9/' "$work/small.toml" > "$work/other.toml"
if "$pdpipe" study "$work/other.toml" -o "$work/full" "${variants[@]}" 2> "$work/err.txt"; then
  fail "a study of another case continued an existing study"
fi
grep -q "holds a study of another case; use --force" "$work/err.txt" || fail "unclear refusal: $(cat "$work/err.txt")"

echo "1 passed, 0 failed"
