#!/usr/bin/env bash
# CTest driver for `sdnav act` (tests/tools/read_model_compare.cmake registers both modes).
#   read_model_compare.sh errors  SDNAV FIXTURE WORK
#       bad inputs: exit 1 (a bad file) or 2 (a bad command line) and exactly one stderr line naming
#       the problem.
#   read_model_compare.sh compare SDNAV FIXTURE WORK PYTHON READ_MODEL_PY
#       tools/read_model.py's actions equal sdnav act's to 1e-5 on random models and states;
#       exits 77 (CTest SKIP_RETURN_CODE) when PYTHON is empty or has no numpy.
set -euo pipefail
mode=$1 sdnav=$2 fixture=$3 work=$4
mkdir -p "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }

# expect_error DESCRIPTION EXIT_STATUS MESSAGE_PART sdnav-args...
expect_error() {
  local what=$1 status=$2 part=$3; shift 3
  local rc=0
  "$sdnav" "$@" 2>"$work/stderr" >/dev/null || rc=$?
  [ "$rc" -eq "$status" ] || fail "$what: exit code $rc, expected $status"
  [ "$(wc -l <"$work/stderr")" -eq 1 ] || fail "$what: stderr is not one line: $(cat "$work/stderr")"
  grep -qF -- "$part" "$work/stderr" || fail "$what: stderr lacks '$part': $(cat "$work/stderr")"
  echo "ok: $what -> $(cat "$work/stderr")"
}

if [ "$mode" = errors ]; then
  "$fixture" sddpg_actor "$work/m.safetensors" "$work/good.csv" 4 1
  good="$work/good.csv" model="$work/m.safetensors" out="$work/out.csv"
  printf '0.5,0.1\n' >"$work/short.csv"
  { head -n 2 "$good"; tail -n 1 "$good" | sed 's/^[^,]*,[^,]*,/0,oops,/'; } >"$work/nan.csv"
  names=$(printf 's%d,' $(seq 0 19)); names=${names%,}
  printf '%s\n' "$names" >"$work/empty.csv"
  # A first row that is data with a bad value is not a header (it used to be dropped silently).
  { tail -n 1 "$good" | sed 's/^[^,]*,/nan,/'; tail -n 1 "$good"; } >"$work/nan_first.csv"
  { tail -n 1 "$good" | sed 's/^[^,]*,/speed,/'; tail -n 1 "$good"; } >"$work/text_first.csv"
  { printf 'a,b,c\n'; tail -n 1 "$good"; } >"$work/short_header.csv"
  head -c 100 "$model" >"$work/truncated.safetensors"
  "$fixture" critic "$work/critic.safetensors" "$work/unused.csv" 1 2
  expect_error "a critic for a model" 1 "not an actor" act --model "$work/critic.safetensors" --input "$good" --output "$out"
  expect_error "a critic to evaluate" 1 "not an actor" eval --model "$work/critic.safetensors" --scenes 1 --missions 1
  expect_error "missing model" 1 "cannot open" act --model "$work/absent" --input "$good" --output "$out"
  expect_error "truncated model" 1 "runs past the end of the file" act --model "$work/truncated.safetensors" --input "$good" --output "$out"
  expect_error "wrong column count" 1 "short.csv line 1: 2 columns, expected 20" act --model "$model" --input "$work/short.csv" --output "$out"
  expect_error "bad number" 1 "nan.csv line 3 column 2: 'oops' is not a finite number" act --model "$model" --input "$work/nan.csv" --output "$out"
  expect_error "nan in a headerless first row" 1 "nan_first.csv line 1 column 1: 'nan' is not a finite number" act --model "$model" --input "$work/nan_first.csv" --output "$out"
  expect_error "text in a headerless first row" 1 "text_first.csv line 1 column 1: 'speed' is not a finite number" act --model "$model" --input "$work/text_first.csv" --output "$out"
  expect_error "header of the wrong width" 1 "short_header.csv line 1: a header of 3 column names, expected 20" act --model "$model" --input "$work/short_header.csv" --output "$out"
  expect_error "no rows" 1 "empty.csv: no state rows" act --model "$model" --input "$work/empty.csv" --output "$out"
  # A model with a memory reads the observation and the previous action: 20 columns are too few.
  "$fixture" memory_actor "$work/memory.safetensors" "$work/memory.csv" 4 1
  expect_error "observations without the previous action" 1 "good.csv line 1: a header of 20 column names, expected 23" act --model "$work/memory.safetensors" --input "$good" --output "$out"
  "$sdnav" act --model "$work/memory.safetensors" --input "$work/memory.csv" --output "$work/memory-out.csv" ||
    fail "act refused a memory model's own 23-column states"
  expect_error "unwritable output" 1 "cannot create a file beside" act --model "$model" --input "$good" --output "$work/no/such/dir/out.csv"
  # A model trained with other observation scales is refused, by act as by eval.
  "$fixture" sddpg_actor "$work/tall.safetensors" "$work/tall.csv" 4 1 300
  expect_error "model of other scales" 1 "ceiling was 300" act --model "$work/tall.safetensors" --input "$good" --output "$out"
  expect_error "eval refuses the same model" 1 "ceiling was 300" eval --model "$work/tall.safetensors" --scenes 1 --missions 1 --quiet
  printf '{"env": {"ceiling": 300}}\n' >"$work/tall-world.json"
  "$sdnav" act --model "$work/tall.safetensors" --config "$work/tall-world.json" --input "$good" --output "$work/tall-out.csv" ||
    fail "act refused a model in the world it was trained in"
  expect_error "neither model nor policy" 2 "exactly one of --model" act --input "$good" --output "$out"
  expect_error "unknown policy" 2 "zigzag" act --policy zigzag --input "$good" --output "$out"
  [ ! -e "$out" ] || fail "an output file was written despite the errors"
  # A controller stands where a model does: one action row per state, every value in [-1, 1].
  for policy in straight apf; do
    "$sdnav" act --policy $policy --input "$good" --output "$work/$policy.csv" || fail "act --policy $policy failed"
    rows=$(tail -n +2 "$work/$policy.csv" | awk -F, 'NF == 3 && $1 >= -1 && $1 <= 1 && $2 >= -1 && $2 <= 1 && $3 >= -1 && $3 <= 1' | wc -l)
    [ "$rows" -eq "$(grep -c . "$good")" ] || [ "$rows" -eq "$(($(grep -c . "$good") - 1))" ] ||
      fail "act --policy $policy wrote $rows valid rows"
  done
  exit 0
fi

[ "$mode" = compare ] || fail "unknown mode '$mode'"
python=${5:-} read_model=$6
if [ -z "$python" ] || ! "$python" -c "import numpy" 2>/dev/null; then
  echo "skipped: no python3 with numpy (configure with -DSDNAV_NUMPY_PYTHON=/path/to/python3)"
  exit 77
fi
for kind in sddpg_actor mlp_actor mapped_actor memory_actor layer_norm_actor recurrent_actor; do
  "$fixture" "$kind" "$work/$kind.safetensors" "$work/$kind-states.csv" 500 11
  "$sdnav" act --model "$work/$kind.safetensors" --input "$work/$kind-states.csv" --output "$work/$kind-cli.csv"
  "$python" "$read_model" --quiet "$work/$kind.safetensors" --input "$work/$kind-states.csv" --output "$work/$kind-py.csv"
  "$python" - "$kind" "$work/$kind-cli.csv" "$work/$kind-py.csv" <<'PY'
import sys
import numpy as np
kind, cli_path, py_path = sys.argv[1:]
with open(cli_path) as f, open(py_path) as g:
    assert f.readline() == g.readline(), "headers differ"
cli = np.loadtxt(cli_path, delimiter=",", skiprows=1, ndmin=2)
py = np.loadtxt(py_path, delimiter=",", skiprows=1, ndmin=2)
assert cli.shape == py.shape == (500, 3), (cli.shape, py.shape)
assert np.all(np.abs(cli) <= 1.0), "sdnav act wrote an action outside [-1, 1]"
diff = np.max(np.abs(cli - py))
print("%s: %d actions, max |sdnav act - read_model.py| = %.3g" % (kind, cli.size, diff))
sys.exit(0 if diff <= 1e-5 else 1)
PY
done
# --episodes: both keep the memory through each episode's rows themselves (the previous action, a
# recurrent actor's state: zeros where an episode starts), from rows that number the episode and
# hold the observation alone.
for kind in memory_actor recurrent_actor; do
"$python" - "$work/$kind-states.csv" "$work/episodes.csv" <<'PY'
import sys
rows = [line.strip().split(",")[:20] for line in open(sys.argv[1]) if line.strip() and line[0] not in "sv"]
with open(sys.argv[2], "w") as out:
    for i, obs in enumerate(rows[:60]):
        out.write(",".join([str(i // 7)] + obs) + "\n")  # episodes of 7 steps
PY
"$sdnav" act --model "$work/$kind.safetensors" --input "$work/episodes.csv" --episodes --output "$work/episodes-cli.csv"
"$python" "$read_model" --quiet "$work/$kind.safetensors" --input "$work/episodes.csv" --episodes --output "$work/episodes-py.csv"
"$python" - "$kind" "$work/episodes-cli.csv" "$work/episodes-py.csv" <<'PY'
import sys
import numpy as np
kind, cli_path, py_path = sys.argv[1:]
cli = np.loadtxt(cli_path, delimiter=",", skiprows=1, ndmin=2)
py = np.loadtxt(py_path, delimiter=",", skiprows=1, ndmin=2)
assert cli.shape == py.shape == (60, 3), (cli.shape, py.shape)
diff = np.max(np.abs(cli - py))
print("%s --episodes: %d actions, max |sdnav act - read_model.py| = %.3g" % (kind, cli.size, diff))
sys.exit(0 if diff <= 1e-4 else 1)
PY
done
