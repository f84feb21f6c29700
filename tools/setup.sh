#!/usr/bin/env bash
# One-step set-up for a fresh Debian 12 machine (run as root):
#   bash tools/setup.sh run    install what the main job needs, build the sdnav tool, run the main job
#   bash tools/setup.sh test   install the rest, build everything else, run every test (CTest)
# Each step skips what is already done: installed packages, a configured build tree, built objects.
# Both modes configure the one build tree with the same compile flags, so `test` after `run`
# compiles only what `run` did not need (the tests, benchmarks, fuzzers, the Python module).
set -euo pipefail

mode=${1:-}
case "$mode" in
  run|test) ;;
  *) echo "usage: bash tools/setup.sh run|test" >&2; exit 2 ;;
esac

root=$(cd "$(dirname "$0")/.." && pwd)
build=${SDNAV_BUILD_DIR:-$root/build}

# What the main job needs: the compiler, CMake and the libraries of the sdnav tool.
packages=(
  build-essential cmake git pkg-config
  libeigen3-dev libceres-dev
  libopencv-dev  # the only Debian package with OpenCVConfig.cmake
  libcli11-dev nlohmann-json3-dev
)
# What only the tests need (setup.sh test).
test_packages=(
  libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-numpy
  python3-dev pybind11-dev python3-pybind11  # the sdnav Python module (docs/python.md)
  clang libclang-rt-14-dev
  slurm-wlm munge  # tools/slurm/local_cluster.sh: the one-node cluster of the `slurm` test
)
[ "$mode" = test ] && packages+=("${test_packages[@]}")

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  apt-get update -qq
  DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# Configures the build tree. Warnings are errors in both modes (one set of compile flags, so
# neither mode recompiles the other's objects), and so CI, which runs `test`, fails on a new
# warning. Only the tests' own targets depend on SDNAV_BUILD_TESTS.
configure() {
  local werror=$1 tests=$2
  if [ ! -f "$build/CMakeCache.txt" ]; then
    cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSDNAV_WERROR="$werror" -DSDNAV_BUILD_TESTS="$tests"
  else
    # cheap; regenerates a tree whose Makefiles were lost
    cmake -S "$root" -B "$build" -DSDNAV_WERROR="$werror" -DSDNAV_BUILD_TESTS="$tests" > /dev/null
  fi
}

# Builds the main job's tool. A warning that only another compiler or instruction-set level
# shows must not stop a user's run: the tool is then built again with warnings allowed (`test`
# still fails on it, as CI should).
build_tool() {
  local log="$build/setup-run-build.log"
  configure ON OFF
  if cmake --build "$build" --target sdnav -j "$(nproc)" 2>&1 | tee "$log"; then return; fi
  grep -q "all warnings being treated as errors" "$log" || exit 1
  echo "setup: the build stopped on a compiler warning; building again with warnings allowed" >&2
  configure OFF OFF
  cmake --build "$build" --target sdnav -j "$(nproc)"
}

# The headline of the main job: Table III's success rates per algorithm and world, and where
# the figures are.
print_headline() {
  local out=$1 table="$1/tables/table3.csv"
  echo
  if [ ! -f "$table" ]; then
    echo "Table III was not made; $out/README.md says why"
    return
  fi
  echo "Table III, success rate (all four metrics with 95 % intervals: $out/tables/table3.md)"
  awk -F, '
    NR == 1 { for (c = 3; c <= NF; c += 3) algorithm[++n] = $c; next }
    $2 == "Success rate" {
      world[++w] = $1
      for (a = 1; a <= n; ++a) rate[a, w] = $(3 * a)
    }
    END {
      printf "  %-12s", ""
      for (e = 1; e <= w; ++e) printf " %9s", world[e]
      printf "\n"
      for (a = 1; a <= n; ++a) {
        printf "  %-12s", algorithm[a]
        for (e = 1; e <= w; ++e) {
          if (rate[a, e] == "nan" || rate[a, e] == "") printf " %9s", "n/a"
          else printf " %7.1f %%", 100 * rate[a, e]
        }
        printf "\n"
      }
    }' "$table"
  echo "Figures: $out/figures/ ($(find "$out/figures" -name '*.png' 2>/dev/null | wc -l) PNG files); all of it, with captions: $out/README.md"
}

if [ "$mode" = test ]; then
  configure ON ON
  cmake --build "$build" -j "$(nproc)"
  cd "$build"
  ctest --output-on-failure -j "$(nproc)" --timeout 900
else
  build_tool
  # The main job: train, evaluate and draw the paper's evidence on the quick budget; re-running
  # skips finished runs and resumes interrupted ones.
  "$build/tools/sdnav" reproduce --budget quick --out "$root/results/quick"
  print_headline "$root/results/quick"
fi
