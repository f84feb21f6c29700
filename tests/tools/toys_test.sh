#!/usr/bin/env bash
# CTest driver: a controller and a world layout, each registered in one file of its own
# (tests/tools/toy_controller.cpp, toy_layout.cpp), fly through `sdnav eval` as built-in ones do,
# and an unknown name of either is refused listing the toy among the known.
#   toys_test.sh SDNAV_WITH_TOYS WORK
set -euo pipefail
sdnav=$1 work=$2
rm -rf "$work" && mkdir -p "$work"
fail() { echo "FAIL: $*" >&2; exit 1; }

"$sdnav" eval --policy hover --env ENV-I --scenes 1 --missions 3 --out "$work/hover.json" >"$work/stdout"
python3 - "$work/hover.json" <<'PY' || fail "the hover flights are not what a hover does"
import json, sys
r = json.load(open(sys.argv[1]))
s = r["summary"]
assert r["series"] == "hover", r["series"]
assert r["policy"] == {"kind": "controller", "name": "hover"}, r["policy"]
assert s["missions"] == 3 and s["success"]["count"] == 0 and s["collision"]["count"] == 0, s
assert s["stray"]["count"] == 3, s  # every mission ends at the step limit where it started
PY
grep -q "stray       100.0 %" "$work/stdout" || fail "eval's summary lacks the strays: $(cat "$work/stdout")"

rc=0
"$sdnav" eval --policy nosuch --scenes 1 --missions 1 2>"$work/stderr" >/dev/null || rc=$?
[ "$rc" -eq 2 ] || fail "an unknown controller: exit $rc, expected 2"
grep -qF "straight, apf, wallfollow, hover" "$work/stderr" || fail "the refusal does not list the toy: $(cat "$work/stderr")"
# The open layout: ENV-I's settings with no obstacle. straight, blind to its range finders, arrives
# on every task there; in ENV-I's grid on the same seed it does not.
"$sdnav" config --env ENV-I >"$work/grid.json"
python3 - "$work/grid.json" "$work/open.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["env"]["layout"] = "open"
json.dump(c, open(sys.argv[2], "w"))
PY
"$sdnav" eval --policy straight --config "$work/open.json" --scenes 2 --missions 10 --seed 5 --out "$work/open-eval.json" >/dev/null
"$sdnav" eval --policy straight --config "$work/grid.json" --scenes 2 --missions 10 --seed 5 --out "$work/grid-eval.json" >/dev/null
python3 - "$work/open-eval.json" "$work/grid-eval.json" <<'PY' || fail "straight did not fly the open layout as an empty world"
import json, sys
open_world, grid = (json.load(open(p)) for p in sys.argv[1:3])
assert open_world["env"]["layout"] == "open", open_world["env"]["layout"]
assert open_world["summary"]["success"]["count"] == 20, open_world["summary"]
assert grid["summary"]["success"]["count"] < 20, grid["summary"]
PY
sed 's/"layout": *"open"/"layout": "nowhere"/' "$work/open.json" >"$work/nowhere.json"
rc=0
"$sdnav" eval --policy straight --config "$work/nowhere.json" --scenes 1 --missions 1 2>"$work/stderr" >/dev/null || rc=$?
[ "$rc" -ne 0 ] || fail "an unknown layout was flown"
[ "$(wc -l <"$work/stderr")" -eq 1 ] || fail "an unknown layout: stderr is not one line: $(cat "$work/stderr")"
grep -qF "env.layout must be one of grid, walls, open" "$work/stderr" || fail "the refusal does not list the toy layout: $(cat "$work/stderr")"
echo "ok: hover flew 3 missions, all at the step limit; straight arrived 20 of 20 in the open layout; unknown names list the toys"
