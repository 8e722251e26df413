#!/usr/bin/env bash
# Installs what is missing, then configures and builds into a build folder.
# Usage: .ci/build.sh BUILD_DIR [extra cmake arguments]
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/setup.sh
dir=${1:?usage: .ci/build.sh BUILD_DIR [cmake args]}
shift
cmake -S . -B "$dir" -G Ninja "$@" >/dev/null
cmake --build "$dir" -j "$(nproc)"
