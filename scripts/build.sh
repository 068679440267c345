#!/usr/bin/env bash
# Configures (Release) and builds pdpipe and its tests in build/. Extra arguments go to CMake's
# configure and win over the defaults (CI: scripts/build.sh -DPDP_WERROR=ON).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release -DPDP_WERROR=OFF "$@" > build.log 2>&1 || { cat build.log; exit 1; }
cmake --build build -j"$(nproc)" >> build.log 2>&1 || { tail -n 60 build.log; exit 1; }
echo "build: ok (log in build.log)"
