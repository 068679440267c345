#!/usr/bin/env bash
# Rewrites the generated key reference of cases/README.md (between its markers) from
# `pdpipe keys --markdown`. Usage: scripts/update-key-reference.sh [PDPIPE]
set -euo pipefail
cd "$(dirname "$0")/.."
pdpipe=${1:-build/pdpipe}
readme=cases/README.md
{
  sed -n '1,/^<!-- BEGIN pdpipe keys --markdown -->$/p' "$readme"
  "$pdpipe" keys --markdown
  sed -n '/^<!-- END pdpipe keys --markdown -->$/,$p' "$readme"
} > "$readme.new"
mv "$readme.new" "$readme"
