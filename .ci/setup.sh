#!/usr/bin/env bash
# Installs the Debian packages Paprsek builds, tests and runs with.
# Idempotent: only missing packages are installed. Runs as root, or through sudo.
# --bench also installs what paprsek-bench and its report need: Embree (the
# reference kernels), the Stanford bunny (glmark2-data) and matplotlib.
set -euo pipefail

bench=0
for arg in "$@"; do
  case "$arg" in
    --bench) bench=1 ;;
    *) echo "setup: unknown option: $arg (known: --bench)" >&2; exit 2 ;;
  esac
done

packages=(
  build-essential cmake ninja-build pkg-config clang lld libclang-rt-14-dev
  libboost-dev libssl-dev
  nlohmann-json3-dev libcli11-dev libspdlog-dev libfmt-dev
  libtbb-dev libtinyobjloader-dev libpng-dev libturbojpeg0-dev libjpeg62-turbo-dev
  libzstd-dev
  libglfw3-dev libglm-dev libepoxy-dev libimgui-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  xvfb xauth mesa-utils libgl1-mesa-dri
  python3
)
if [ "$bench" -eq 1 ]; then
  packages+=(libembree-dev glmark2-data python3-matplotlib)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

sudo=""
if [ "$(id -u)" -ne 0 ]; then
  command -v sudo >/dev/null || { echo "setup: need root or sudo to install: ${missing[*]}" >&2; exit 1; }
  sudo="sudo"
fi
echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
