#!/usr/bin/env bash
# `pdpipe bondlaw --target-gf` then `--fracture-energy` on a case with that beta_t gives the target
# back; the table without the flags is still plain CSV.
set -euo pipefail
pdpipe=$1 src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sed "s/ANGLE/45/g" "$src/tests/data/tiny-flaw.toml" > "$work/case.toml"
beta=$("$pdpipe" bondlaw "$work/case.toml" --target-gf 50 | sed -n 's/^beta_t = //p')
sed "s/^beta_t = .*/beta_t = $beta/" "$work/case.toml" > "$work/fit.toml"
gf=$("$pdpipe" bondlaw "$work/fit.toml" --fracture-energy | sed -n 's/^G_F = \([^ ]*\) J\/m^2$/\1/p')
python3 -c "import sys; g=float('$gf'); sys.exit(0 if abs(g-50)<1e-6*50 else 'G_F %g, wanted 50' % g)"
"$pdpipe" bondlaw "$work/case.toml" --n 3 | python3 -c "
import csv, sys
rows = list(csv.reader(sys.stdin))
assert rows[0] == ['s', 'g_over_c', 'alpha', 'w_over_c'], rows[0]
assert len(rows) == 4 and all(len(r) == 4 for r in rows), rows"
! "$pdpipe" bondlaw "$work/case.toml" --target-gf 1 2> "$work/err"
grep -q "material.beta_t" "$work/err"
echo ok
