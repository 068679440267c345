#!/bin/sh
# Runs a command under a private Xvfb (Debian's VTK renders only through GLX, docs/stack.md §3).
# Unlike `xvfb-run -a`, whose free-display guess races with every other Xvfb started on the
# machine at the same moment (seen: a render test connected to another user's :99 and aborted
# when that server went away), Xvfb -displayfd picks a free display itself, atomically.
# Usage: with_xvfb.sh COMMAND [ARGS...]
set -eu
numfile=$(mktemp)
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$numfile" 2>/dev/null &
server=$!
trap 'kill "$server" 2>/dev/null; wait "$server" 2>/dev/null; rm -f "$numfile"' EXIT
tries=0
until [ -s "$numfile" ]; do
  tries=$((tries + 1))
  if [ "$tries" -gt 200 ] || ! kill -0 "$server" 2>/dev/null; then
    echo "with_xvfb.sh: Xvfb did not start" >&2
    exit 1
  fi
  sleep 0.05
done
DISPLAY=":$(head -n 1 "$numfile")"
export DISPLAY
rc=0
"$@" || rc=$?
exit "$rc"
