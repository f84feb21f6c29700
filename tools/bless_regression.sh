#!/usr/bin/env bash
# Re-bless the seed-fixed reward curves in data/regression/ after an intended change.
#   bash tools/bless_regression.sh [build-dir]     (default: build)
# Runs exactly what CTest's regression_<algo> tests run, and writes their references.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${1:-$root/build}
cmake --build "$build" --target sdnav -j "$(nproc)"
episodes=$(sed -n 's/^set(SDNAV_REGRESSION_EPISODES \([0-9]*\))/\1/p' "$root/tests/regression/CMakeLists.txt")
seed=$(sed -n 's/^set(SDNAV_REGRESSION_SEED \([0-9]*\))/\1/p' "$root/tests/regression/CMakeLists.txt")
for algo in sddpg ddpg td3; do
  cmake -DSDNAV="$build/tools/sdnav" -DALGO=$algo -DEPISODES="$episodes" -DSEED="$seed" \
        -DREFERENCE="$root/data/regression/$algo.csv" -DWORK="$build/bless/$algo" -DBLESS=ON \
        -P "$root/tests/regression/check_curve.cmake"
done
echo "review with: git diff data/regression/"
