#!/usr/bin/env bash
# tools/flight_report.py on a real evaluation: straight (no learning) in the dense ENV-II fails
# often; the report must account for every failed mission, classify each collision by what it hit,
# and refuse a missing result file in one line. Then apf in a walls world: stuck, and drawn.
#   flight_report_test.sh SDNAV PYTHON FLIGHT_REPORT WORK
set -euo pipefail
sdnav=$1 python=$2 report=$3 work=$4
rm -rf "$work" && mkdir -p "$work"
"$sdnav" eval --policy straight --env ENV-II --scenes 1 --missions 20 --seed 5 --quiet \
  --out "$work/r.json" --trajectories "$work/r" > /dev/null
"$python" "$report" "$work/r.json" "$work/r" > "$work/report.txt"
expected=$("$python" -c "import json,sys; s=json.load(open(sys.argv[1]))['summary']; print(s['collision']['count'] + s['stray']['count'])" "$work/r.json")
[ "$expected" -gt 0 ] || { echo "straight did not fail in ENV-II: the test needs failures"; exit 1; }
grep -q "^$expected failed missions with trajectories of 20:" "$work/report.txt" \
  || { echo "report does not count $expected failures:"; cat "$work/report.txt"; exit 1; }
lines=$(grep -c "^scene " "$work/report.txt")
[ "$lines" -eq "$expected" ] || { echo "$lines mission lines for $expected failures"; exit 1; }
# straight never strays: every failure is a collision with what it hit and whether it was seen
# (or, for an obstacle's roof, that it came down onto it).
if grep "^scene " "$work/report.txt" | grep -vqE "collision ((ground|obstacle|boundary) (seen|unseen)|obstacle top)"; then
  echo "unclassified failure:"; cat "$work/report.txt"; exit 1
fi
if "$python" "$report" "$work/missing.json" "$work/r" 2> "$work/err.txt"; then echo "missing file accepted"; exit 1; fi
grep -q "^flight_report.py: error: " "$work/err.txt" || { cat "$work/err.txt"; exit 1; }
[ "$(wc -l < "$work/err.txt")" -eq 1 ] || { echo "error is not one line"; exit 1; }
# apf in the walls worlds: its strays are the potential field's local minimum in front of a dead
# end or a courtyard's wall, and --draw draws them (through sdnav figures --flights) into one PNG.
"$sdnav" eval --policy apf --env WALLS-SPARSE --scenes 1 --missions 10 --seed 7 --quiet \
  --out "$work/w.json" --trajectories "$work/w" > /dev/null
"$python" "$report" "$work/w.json" "$work/w" --draw "$work/w.png" --sdnav "$sdnav" > "$work/walls.txt"
stuck=$(grep -c "stray: stuck at a local minimum" "$work/walls.txt" || true)
[ "$stuck" -ge 5 ] || { echo "apf in WALLS-SPARSE: $stuck of its failures stuck at a local minimum"; cat "$work/walls.txt"; exit 1; }
[ -s "$work/w.png" ] && [ "$(head -c 4 "$work/w.png" | tail -c 3)" = "PNG" ] || { echo "no PNG drawn"; exit 1; }
if "$python" "$report" "$work/w.json" "$work/w" --draw "$work/w.png" --sdnav /nonexistent/sdnav 2> "$work/err.txt"; then
  echo "a missing sdnav was accepted"; exit 1
fi
[ "$(wc -l < "$work/err.txt")" -eq 1 ] && grep -q "^flight_report.py: error: " "$work/err.txt" || { cat "$work/err.txt"; exit 1; }
echo "flight_report: $expected failures accounted for; apf stuck at a local minimum in $stuck walls missions"
