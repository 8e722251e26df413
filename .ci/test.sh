#!/usr/bin/env bash
# Builds everything (release) and runs the whole test suite.
# Extra cmake arguments may follow, e.g. -DPAPRSEK_WERROR=ON.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/build.sh build "$@"
ctest --test-dir build --output-on-failure -j "$(nproc)"
