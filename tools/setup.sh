#!/usr/bin/env bash
# Installs every Debian 12 package the project needs and builds it (Release)
# into build/. Re-running it is cheap: apt skips what is there, ccache and
# CMake skip what is built. Needs root for apt-get (or run as a sudoer).
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build ccache pkg-config git
  libeigen3-dev libopencv-dev
  cyclonedds-dev cyclonedds-tools          # libddsc, idlc, ddsperf
  libembree-dev libassimp-dev librecast-dev  # librecast-dev: Recast's heightfield (--walkable recast)
  libyaml-cpp-dev nlohmann-json3-dev zlib1g-dev libzstd-dev   # zstd + CRC-32: MCAP recordings
  libwebsocketpp-dev libasio-dev           # the Foxglove WebSocket server and the monitor page
  libtorch-dev libopenblas0-pthread      # libtorch on OpenBLAS, not the reference BLAS
  libgtest-dev libgmock-dev googletest libbenchmark-dev
  graphviz iproute2 python3                # python3: the Python module, tests that edit files (tests/cli/*.sh)
  openssl                                  # DDS Security files (feudalnav security init)
  libcli11-dev gnuplot-nox                 # command line (tools/cli/cli.hpp); bench charts
  pybind11-dev python3-dev                 # the Python module (python/)
  python3-numpy python3-pandas             # recordings as arrays, feudalnav.bench(...).frame() (python/)
  python3-torch python3-opencv             # the PyTorch WayNet actor (graphs/examples/python/)
  python3-pytest                           # runs tests/python/ under ctest
  slurm-wlm munge                          # the one-node Slurm cluster of tests/cli/slurm_cluster.sh
  xvfb xdotool                             # the teleop window test (a virtual display, synthetic clicks)
  clang libclang-rt-14-dev                 # the libFuzzer targets (tests/fuzz/, docs/FUZZING.md)
  nodejs chromium                          # independent clients in tests (tests/js/): MCAP, Foxglove, the page
)

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${#missing[@]} Debian packages: ${missing[*]}"
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

# The tests' independent readers and clients (tests/js/package-lock.json),
# from the npm registry. Without them those tests skip, saying so.
if ! command -v npm > /dev/null; then
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends npm || true
fi
if command -v npm > /dev/null && [ ! -d tests/js/node_modules/@mcap/core ]; then
  npm ci --prefix tests/js --no-audit --no-fund || echo "setup: npm ci failed; the tests that need node will skip"
fi

BUILD_DIR=${BUILD_DIR:-build}
cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release "$@"
cmake --build "$BUILD_DIR" -j"$(nproc)"
echo "setup: built into $BUILD_DIR/ (feudalnav: $BUILD_DIR/tools/feudalnav)"
