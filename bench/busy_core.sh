#!/usr/bin/env bash
# busy_core.sh [PDPIPE] [ROUNDS]: `pdpipe bench` with 1 and 2 threads, alternately, first on an
# idle machine, then with one busy process (`yes`) pinned to core 0, as on a shared machine;
# each with pdpipe's default passive wait and with libgomp's own spinning default
# (GOMP_SPINCOUNT=300000, what pdpipe ran with before it chose passive: src/app/main.cpp).
# Prints one line per run: machine, wait, threads, seconds of the 50 timed steps.
set -euo pipefail
pdpipe=${1:-build/pdpipe}
rounds=${2:-3}
bench() {  # MACHINE WAIT THREADS
  local s
  if [ "$2" = spin ]; then
    s=$(GOMP_SPINCOUNT=300000 "$pdpipe" bench --points 250000 --m 4 --steps 50 --threads "$3")
  else
    s=$("$pdpipe" bench --points 250000 --m 4 --steps 50 --threads "$3")
  fi
  printf '%-5s %-8s threads=%s seconds=%s\n' "$1" "$2" "$3" "$(sed 's/.*"seconds":\([0-9.e+-]*\).*/\1/' <<< "$s")"
}
round() {  # MACHINE
  for wait in passive spin; do for t in 1 2; do bench "$1" "$wait" "$t"; done; done
}
for _ in $(seq "$rounds"); do round idle; done
taskset -c 0 yes > /dev/null &
busy=$!
trap 'kill "$busy"' EXIT
for _ in $(seq "$rounds"); do round busy; done
