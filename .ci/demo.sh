#!/usr/bin/env bash
# Builds Paprsek and renders the default scene (scene 2, the mirror room).
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/build.sh build
mkdir -p out
build/server/paprsek-render scenes/mirrors.json -o out/demo.png --size 1280x720 --aa 2
