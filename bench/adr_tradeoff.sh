#!/usr/bin/env bash
# Run time against error of the ADR load stepping (docs/model.md §6.2) on the coarse intact case:
# the paper's one iteration per 5e-8 m increment, larger increments, and increments iterated
# to a residual tolerance. Prints a CSV table. Usage: bench/adr_tradeoff.sh [BUILD_DIR] [OUT_DIR]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-"$root/build"}
out=${2:-"$root/runs/adr-tradeoff"}
mkdir -p "$out"
base="$root/cases/paper/4.1-intact-compression-coarse.toml"
echo "variant,rate_m_per_step,steps,iterations_per_step,tolerance,force_evaluations,wall_s,peak_stress_MPa,peak_strain"
variant() {  # NAME RATE STEPS ITERATIONS TOLERANCE
  sed -e "s/^rate = .*/rate = $2/" -e "s/^steps = .*/steps = $3/" -e "s/^every = .*/every = 0/" \
      -e "s/^iterations_per_step = .*/iterations_per_step = $4\ntolerance = $5/" \
      -e "s/^name = .*/name = \"adr-$1\"/" "$base" > "$out/$1.toml"
  "$build/pdpipe" run "$out/$1.toml" -o "$out/$1" --force --no-render --quiet
  python3 - "$out/$1/summary.json" "$1" "$2" "$3" "$4" "$5" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
print(",".join(sys.argv[2:7]) + f",{s['force_evaluations']},{s['wall_s']:.1f},{s['peak_stress_MPa']:.2f},{s['peak_strain']:.5f}")
PY
}
variant paper-1it -5e-8 12000 1 0
variant rate4x-1it -2e-7 3000 1 0
variant rate20x-1it -1e-6 600 1 0
variant rate20x-tol1e-2 -1e-6 600 200 1e-2
variant rate20x-tol1e-3 -1e-6 600 400 1e-3
