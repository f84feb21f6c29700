#!/usr/bin/env bash
# CTest driver: a controller, a world layout, a memory kind and an algorithm, each registered in one
# file of its own (tests/tools/toy_controller.cpp, toy_layout.cpp, toy_memory.cpp, toy_algorithm.cpp),
# fly through `sdnav eval` (the memory and the algorithm also through `train`, the memory through
# `act --episodes`) as built-in ones do, and an unknown name of each is refused listing the toy.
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
# The step_count memory: an agent trains with it, its model file records it, eval flies it, and
# `act --episodes` keeps it through each episode's rows: its actions equal stateless act's on rows
# that spell the memory's column out (a quarter per step, restarting with each episode).
"$sdnav" config --algo td3 >"$work/memory.json"
python3 - "$work/memory.json" <<'PY'
import json, sys
c = json.load(open(sys.argv[1]))
c["agent"]["actor_memory"] = "step_count"
c["agent"]["batch_size"] = c["agent"]["learning_starts"] = 16
json.dump(c, open(sys.argv[1], "w"))
PY
"$sdnav" train --config "$work/memory.json" --episodes 2 --out "$work/memory-run" --quiet >/dev/null
model=$work/memory-run/model.safetensors
"$sdnav" eval --model "$model" --env ENV-I --scenes 1 --missions 2 --out "$work/memory-eval.json" >/dev/null
python3 - "$work/memory-eval.json" "$work/episodes.csv" "$work/stateless.csv" <<'PY' || fail "the memory's model was not flown as recorded"
import json, random, sys
r = json.load(open(sys.argv[1]))
assert r["policy"]["actor_memory"] == "step_count" and r["policy"]["actor_memory_width"] == 1, r["policy"]
assert r["summary"]["missions"] == 2, r["summary"]
random.seed(3)
with open(sys.argv[2], "w") as episodes, open(sys.argv[3], "w") as stateless:
    for episode, steps in ((7, 3), (8, 2)):
        for t in range(steps):
            obs = ["%.6f" % random.uniform(0.05, 0.95) for _ in range(20)]
            episodes.write(",".join([str(episode)] + obs) + "\n")
            stateless.write(",".join(obs + [repr(0.25 * t)]) + "\n")
PY
"$sdnav" act --model "$model" --input "$work/episodes.csv" --episodes --output "$work/episode-actions.csv"
"$sdnav" act --model "$model" --input "$work/stateless.csv" --output "$work/stateless-actions.csv"
sed 's/,[0-9.]*$/,0/' "$work/stateless.csv" >"$work/forgetful.csv"  # the same rows, the count at 0
"$sdnav" act --model "$model" --input "$work/forgetful.csv" --output "$work/forgetful-actions.csv"
# One row at a time (--episodes) and a batch differ in the last bits only (float32 summation order).
python3 - "$work/episode-actions.csv" "$work/stateless-actions.csv" "$work/forgetful-actions.csv" <<'PY' || fail "act --episodes did not keep the memory through the episodes"
import sys
rows = [[[float(v) for v in line.split(",")] for line in open(p).read().splitlines()[1:]] for p in sys.argv[1:4]]
episodes, stateless, forgetful = rows
gap = lambda a, b: max(abs(x - y) for r, s in zip(a, b) for x, y in zip(r, s))
assert len(episodes) == len(stateless) == 5, (len(episodes), len(stateless))
assert gap(episodes, stateless) <= 1e-5, gap(episodes, stateless)
assert gap(stateless, forgetful) > 1e-4, "the memory's column made no difference"
PY
python3 - "$model" <<'PY' || fail "the model file does not record the memory"
import json, struct, sys
data = open(sys.argv[1], "rb").read()
meta = json.loads(data[8:8 + struct.unpack("<Q", data[:8])[0]])["__metadata__"]
assert meta["actor_memory"] == "step_count" and meta["actor_memory_width"] == "1", meta
PY
sed 's/"actor_memory": *"step_count"/"actor_memory": "nosuch"/' "$work/memory.json" >"$work/nosuch.json"
rc=0
"$sdnav" train --config "$work/nosuch.json" --episodes 1 --out "$work/nosuch-run" 2>"$work/stderr" >/dev/null || rc=$?
[ "$rc" -ne 0 ] || fail "an unknown memory kind was trained"
grep -qF "one of none, previous_action, local_map, local_map_wide, local_map_coarse, local_map_goal, step_count" "$work/stderr" || fail "the refusal does not list the toy memory: $(cat "$work/stderr")"
# The td3-ou algorithm: its config is TD3's with OU noise and nothing else, it trains, its model
# file and eval result name it, and an unknown algorithm is refused listing it.
"$sdnav" config --algo td3-ou >"$work/td3-ou.json"
"$sdnav" config --algo td3 >"$work/td3.json"
python3 - "$work/td3-ou.json" "$work/td3.json" <<'PY' || fail "td3-ou's config is not TD3's with OU noise"
import json, sys
toy, td3 = (json.load(open(p)) for p in sys.argv[1:3])
assert (toy["agent"]["algorithm"], td3["agent"]["algorithm"]) == ("td3-ou", "td3")
assert (toy["agent"]["noise"], td3["agent"]["noise"]) == ("ou", "gaussian")
differ = {k for k in toy["agent"] if toy["agent"][k] != td3["agent"][k]}
assert differ == {"algorithm", "noise"} and {**toy, "agent": None} == {**td3, "agent": None}, differ
toy["agent"]["batch_size"] = toy["agent"]["learning_starts"] = 16
json.dump(toy, open(sys.argv[1], "w"))
PY
"$sdnav" train --config "$work/td3-ou.json" --episodes 2 --out "$work/td3-ou-run" --quiet >/dev/null
"$sdnav" eval --model "$work/td3-ou-run/model.safetensors" --env ENV-I --scenes 1 --missions 2 --out "$work/td3-ou-eval.json" >/dev/null
python3 - "$work/td3-ou-eval.json" <<'PY' || fail "the toy algorithm's model was not flown under its name"
import json, sys
r = json.load(open(sys.argv[1]))
assert r["series"] == "td3-ou", r["series"]
assert r["policy"]["algorithm"] == "td3-ou", r["policy"]
PY
rc=0
"$sdnav" train --algo nosuch --episodes 1 --out "$work/nosuch-algo" 2>"$work/stderr" >/dev/null || rc=$?
[ "$rc" -ne 0 ] || fail "an unknown algorithm was trained"
grep -qF "td3-ou" "$work/stderr" || fail "the refusal does not list the toy algorithm: $(cat "$work/stderr")"
echo "ok: hover flew 3 missions, all at the step limit; straight arrived 20 of 20 in the open layout; step_count trained, flew and kept its count through act --episodes; td3-ou trained and flew under its name; unknown names list the toys"
