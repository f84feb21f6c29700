#!/usr/bin/env bash
# One-step set-up for a fresh Debian 12 machine (run as root):
#   bash tools/setup.sh run    install what is missing, build, run the main job
#   bash tools/setup.sh test   install what is missing, build, run every test (CTest)
# Each step skips what is already done: installed packages, a configured build tree.
set -euo pipefail

mode=${1:-}
case "$mode" in
  run|test) ;;
  *) echo "usage: bash tools/setup.sh run|test" >&2; exit 2 ;;
esac

root=$(cd "$(dirname "$0")/.." && pwd)
build=${SDNAV_BUILD_DIR:-$root/build}

packages=(
  build-essential cmake git pkg-config
  libeigen3-dev libceres-dev
  libopencv-dev  # the only Debian package with OpenCVConfig.cmake
  libcli11-dev nlohmann-json3-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy
  python3-cloudpickle python3-typing-extensions  # the vendored Gymnasium of .ci/run (tests/python)
  python3-dev pybind11-dev python3-pybind11  # the sdnav Python module (docs/python.md)
  clang libclang-rt-14-dev
  slurm-wlm munge  # tools/slurm/local_cluster.sh: the one-node cluster of the `slurm` test
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# The tests build with -Werror, so CI fails on a new compiler warning; the main job does not, so a
# newer compiler's new warning cannot stop a user's run.
werror=OFF
[ "$mode" = test ] && werror=ON
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSDNAV_WERROR=$werror
else
  # cheap; regenerates a tree whose Makefiles were lost
  cmake -S "$root" -B "$build" -DSDNAV_WERROR=$werror > /dev/null
fi
cmake --build "$build" -j "$(nproc)"

if [ "$mode" = test ]; then
  cd "$build"
  ctest --output-on-failure -j "$(nproc)" --timeout 900
else
  # The main job: train, evaluate and draw the paper's evidence on the quick budget; re-running
  # skips finished runs and resumes interrupted ones.
  "$build/tools/sdnav" reproduce --budget quick --out "$root/results/quick"
fi
