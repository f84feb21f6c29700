#!/usr/bin/env bash
# Re-bless the seed-fixed reward curves in data/regression/<level>/ after an intended change.
#
#   bash tools/bless_regression.sh [--levels "portable x86-64-v2 ..."] [--work DIR] [--jobs N]
#
# Each instruction-set level computes its own bits (docs/regression.md), so each has its own
# references. For every level (default: all four) the script configures a Release build of that
# level in DIR/<level> (default DIR: build-bless), builds only `sdnav`, runs exactly what CTest's
# regression_<algo> tests run, and writes data/regression/<level>/<algo>.csv. The build trees are
# kept, so a second bless recompiles only what changed (and ccache serves what it has seen).
# A level this CPU cannot run stops the script before anything of that level is written: bless
# the wider levels on a machine that has them (x86-64-v4 needs AVX-512).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
levels="portable x86-64-v2 x86-64-v3 x86-64-v4"
work=$root/build-bless
jobs=$(nproc)
while [[ $# -gt 0 ]]; do
  case $1 in
    --levels) levels=$2; shift 2 ;;
    --work) work=$2; shift 2 ;;
    --jobs) jobs=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "bless_regression.sh: unknown argument '$1' (see --help)" >&2; exit 2 ;;
  esac
done
for level in $levels; do
  case $level in
    portable|x86-64-v2|x86-64-v3|x86-64-v4) ;;
    *) echo "bless_regression.sh: '$level' is not a level (portable x86-64-v2 x86-64-v3 x86-64-v4)" >&2; exit 2 ;;
  esac
done

regression_setting() {  # the value CTest uses, read from tests/regression/CMakeLists.txt
  local value
  value=$(sed -n "s/^set($1 \([0-9]*\))/\1/p" "$root/tests/regression/CMakeLists.txt")
  [[ -n $value ]] || { echo "bless_regression.sh: $1 not found in tests/regression/CMakeLists.txt" >&2; exit 1; }
  echo "$value"
}
episodes=$(regression_setting SDNAV_REGRESSION_EPISODES)
seed=$(regression_setting SDNAV_REGRESSION_SEED)
launcher=()
if command -v ccache > /dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

mkdir -p "$work"
for level in $levels; do
  build=$work/$level
  echo "== $level: building sdnav in $build"
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DSDNAV_ISA="$level" "${launcher[@]}" \
        -DSDNAV_BUILD_TESTS=OFF > "$build.configure.log" \
    || { cat "$build.configure.log" >&2; exit 1; }
  cmake --build "$build" --target sdnav -j "$jobs"
  # The binary refuses, in one line, a CPU below its level.
  if ! "$build/tools/sdnav" --version > /dev/null; then
    echo "bless_regression.sh: this machine cannot run $level; nothing of it was written" >&2
    exit 1
  fi
  built=$("$build/tools/sdnav" --version | sed -n 's/^instruction-set level //p')
  [[ $built == "$level" ]] || { echo "bless_regression.sh: $build reports level '$built', not $level" >&2; exit 1; }
  mkdir -p "$root/data/regression/$level"
  for algo in sddpg ddpg td3 sddpg-twin; do
    cmake -DSDNAV="$build/tools/sdnav" -DALGO=$algo -DEPISODES="$episodes" -DSEED="$seed" \
          -DREFERENCE="$root/data/regression/$level/$algo.csv" -DWORK="$build/bless/$algo" -DBLESS=ON \
          -P "$root/tests/regression/check_curve.cmake"
  done
done

# Which levels compute the same curves: expected for none, but worth knowing when it happens.
for level in $levels; do
  for other in $levels; do
    [[ $level < $other ]] || continue
    if diff -rq "$root/data/regression/$level" "$root/data/regression/$other" > /dev/null; then
      echo "note: $level and $other give identical curves"
    fi
  done
done
echo "review with: git diff --stat data/regression/ && git diff data/regression/"
