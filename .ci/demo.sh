#!/usr/bin/env bash
# The demo: builds Paprsek, starts the render server on localhost with the
# default scene (scene 2, the mirror room) and opens the viewer on it.
# With no display it says how to run headless, and renders the default
# scene to out/demo.png instead.
set -euo pipefail
cd "$(dirname "$0")/.."
bash .ci/build.sh build
port=${PAPRSEK_PORT:-7411}
if [ -z "${DISPLAY:-}" ] && [ -z "${WAYLAND_DISPLAY:-}" ]; then
  mkdir -p out
  build/server/paprsek-render scenes/mirrors.json -o out/demo.png --size 1280x720 --aa 2
  cat <<MSG
demo: no display, so the default scene was rendered to out/demo.png.
To run the viewer headless (software OpenGL, virtual screen):
  build/server/paprsek-server --port $port &
  LIBGL_ALWAYS_SOFTWARE=1 xvfb-run -a -s "-screen 0 1280x720x24" \\
    build/client/paprsek-client --port $port --frames 100 --screenshot out/client.png
MSG
  exit 0
fi
build/server/paprsek-server --port "$port" --scenes scenes &
server=$!
trap 'kill "$server" 2>/dev/null; wait "$server" 2>/dev/null || true' EXIT
build/client/paprsek-client --port "$port"
