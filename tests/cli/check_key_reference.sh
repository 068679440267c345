#!/usr/bin/env bash
# The key reference committed in cases/README.md is what `pdpipe keys --markdown` prints now.
# Usage: check_key_reference.sh PDPIPE SOURCE_DIR
set -euo pipefail
readme=$2/cases/README.md
committed=$(sed -n '/^<!-- BEGIN pdpipe keys --markdown -->$/,/^<!-- END pdpipe keys --markdown -->$/p' "$readme" | sed '1d;$d')
[ -n "$committed" ] || { echo "FAIL: $readme has no key-reference markers" >&2; exit 1; }
if ! diff <(printf '%s\n' "$committed") <("$1" keys --markdown) >&2; then
  echo "FAIL: the key reference in $readme is not current: run scripts/update-key-reference.sh" >&2
  exit 1
fi
echo "key reference current"
