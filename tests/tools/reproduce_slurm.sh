#!/usr/bin/env bash
# CTest driver (tests/tools/reproduce_slurm.cmake): `sdnav reproduce --budget tiny --scheduler slurm`
# on a real one-node Slurm started here (tools/slurm/local_cluster.sh) and stopped on exit.
#   reproduce_slurm.sh SDNAV SOURCE_DIR WORK
# Checks: every task ran as a Slurm job (sacct: COMPLETED), the tables equal a --scheduler local
# run's byte for byte, an array cancelled mid-run (scancel) is finished by a re-run that submits no
# training, a failed task is named with its job id and log, --no-wait then a waiting run, a finished
# folder submits nothing, and the scheduler's bad input gets one line and a non-zero exit.
# Where Slurm cannot start, the test fails with the reason.
set -euo pipefail
sdnav=$1 source=$2 work=$3
rm -rf "$work"
mkdir -p "$work"

fail() { echo "FAIL: $*" >&2; exit 1; }
ok() { echo "ok: $*"; }

# A short private folder (munge's socket path must stay under 108 bytes) and a port of its own, so a
# cluster someone started by hand on this machine is left alone.
export SDNAV_SLURM_DIR
SDNAV_SLURM_DIR=$(mktemp -d /tmp/sdnav-slurm-test.XXXXXX)
export SDNAV_SLURM_PORT=6937
cluster=$source/tools/slurm/local_cluster.sh
cleanup() {
  bash "$cluster" stop || true
  rm -rf "$SDNAV_SLURM_DIR"
}
trap cleanup EXIT
if ! started=$(bash "$cluster" start 2>"$work/cluster.err"); then
  fail "Slurm did not start: $(tail -n 3 "$work/cluster.err" | tr '\n' ' ') (logs: $SDNAV_SLURM_DIR/log)"
fi
eval "$started"  # export SLURM_CONF=...
[ -n "${SLURM_CONF:-}" ] || fail "local_cluster.sh start printed no SLURM_CONF: $started"
ok "cluster up: $(sinfo -h -o '%P %T %c CPUs')"

# sacct_count NAME STATE: job-completion records of jobs named NAME in STATE ("CANCELLED" also
# matches "CANCELLED by 0").
sacct_count() {
  sacct --completion --noheader --parsable2 --format=JobName,State 2>/dev/null | grep -c "^$1|$2" || true
}

# expect_error DESCRIPTION EXIT_CODE MESSAGE_PART command...
expect_error() {
  local what=$1 code=$2 part=$3
  shift 3
  local rc=0
  "$@" >"$work/stdout" 2>"$work/stderr" || rc=$?
  [ "$rc" -eq "$code" ] || fail "$what: exit $rc, expected $code: $(cat "$work/stderr")"
  [ "$(wc -l <"$work/stderr")" -eq 1 ] || fail "$what: stderr is not one line: $(cat "$work/stderr")"
  grep -qF -- "$part" "$work/stderr" || fail "$what: stderr lacks '$part': $(cat "$work/stderr")"
  ok "$what -> $(cat "$work/stderr")"
}

wait_until_idle() {  # none of this user's jobs left in the queue
  local i
  for i in $(seq 1 600); do
    [ -z "$(squeue --me --noheader)" ] && return 0
    sleep 0.5
  done
  fail "jobs still queued after 300 s: $(squeue --me --noheader | head -n 5)"
}

# --- bad input -------------------------------------------------------------------------------
expect_error "misspelt scheduler" 2 "--scheduler" "$sdnav" reproduce --budget tiny --out "$work/x" --scheduler slurmm
expect_error "no sbatch on PATH" 1 "sbatch is not on PATH" \
  env PATH=/nonexistent "$sdnav" reproduce --budget tiny --out "$work/nopath" --scheduler slurm
expect_error "unknown partition" 1 "Invalid partition name specified" \
  "$sdnav" reproduce --budget tiny --out "$work/nopart" --scheduler slurm --partition no_such_partition
expect_error "output folder not writable" 1 "cannot write the output folder /proc/sdnav" \
  "$sdnav" reproduce --budget tiny --out /proc/sdnav --scheduler slurm
expect_error "slurm flag without slurm" 2 "--scheduler slurm" "$sdnav" reproduce --budget tiny --out "$work/x" --no-wait
[ -z "$(squeue --me --noheader)" ] || fail "a refused submission left jobs queued"

# --- the reference: the same budget with local processes ----------------------------------------
start=$(date +%s)
"$sdnav" reproduce --budget tiny --out "$work/local" --quiet >"$work/local.out" 2>&1 || fail "local run: $(tail -n 3 "$work/local.out")"
ok "local tiny reproduction: $(($(date +%s) - start)) s"

# --- submit, cancel the evaluation array mid-run, re-run ------------------------------------------
out=$work/slurm
# The tiny budget's evaluations: 8 models (4 algorithms x 2 seeds) and 2 baselines, each in 4
# worlds and 3 sweeps, the 4 seed-0 models on Fig. 11's dynamic task, and the 8 runs' best-kept
# models in the 4 worlds.
evals=$(((8 + 2) * (4 + 3) + 4 + 8 * 4))
start=$(date +%s)
"$sdnav" reproduce --budget tiny --out "$out" --scheduler slurm --no-wait >"$work/submit.out" 2>&1 ||
  fail "--no-wait submission: $(cat "$work/submit.out")"
grep -q "^submitted train [0-9]* (8 tasks)" "$work/submit.out" || fail "no training array: $(cat "$work/submit.out")"
eval_array=$(sed -n "s/^submitted evaluate \([0-9]*\) (${evals} tasks)\$/\1/p" "$work/submit.out")
[ -n "$eval_array" ] || fail "no evaluation array of $evals tasks: $(cat "$work/submit.out")"
grep -q "^submitted figures [0-9]* (1 task)" "$work/submit.out" || fail "no figures job: $(cat "$work/submit.out")"
for i in $(seq 1 1200); do  # until a few evaluations are done, then cancel the rest of the array
  [ "$(find "$out/slurm/tasks" -name "${eval_array}_*.exit" | wc -l)" -ge 4 ] && break
  sleep 0.25
done
scancel "$eval_array"
wait_until_idle
cancelled=$(sacct_count sdnav-evaluate CANCELLED)
[ "$cancelled" -ge 1 ] || fail "scancel cancelled no evaluation task"
[ "$(sacct_count sdnav-figures CANCELLED)" -eq 1 ] || fail "the figures job did not fall with its dependency"
[ ! -e "$out/README.md" ] || fail "README.md written although the evaluation was cancelled"
ok "evaluation array $eval_array cancelled mid-run ($cancelled task(s) CANCELLED)"

"$sdnav" reproduce --budget tiny --out "$out" --scheduler slurm >"$work/rerun.out" 2>"$work/rerun.err" ||
  fail "re-run after scancel: $(tail -n 3 "$work/rerun.err")"
! grep -q "^submitted train" "$work/rerun.out" || fail "the re-run submitted training again: $(cat "$work/rerun.out")"
resubmitted=$(sed -n 's/^submitted evaluate [0-9]* (\([0-9]*\) tasks*)$/\1/p' "$work/rerun.out")
[ -n "$resubmitted" ] && [ "$resubmitted" -lt "$evals" ] || fail "the re-run did not submit only the missing evaluations: $(cat "$work/rerun.out")"
grep -q "^train " "$work/rerun.err" && fail "progress of a training phase that had nothing to do"
grep -q "evaluate   done" "$work/rerun.err" || fail "no progress line: $(cat "$work/rerun.err")"
grep -qF "$out/README.md" "$work/rerun.out" || fail "the re-run did not print the index: $(cat "$work/rerun.out")"
ok "re-run submitted $resubmitted missing evaluation(s) and no training; slurm total $(($(date +%s) - start)) s"

[ "$(sacct_count sdnav-train COMPLETED)" -eq 8 ] || fail "sacct: $(sacct_count sdnav-train COMPLETED) training tasks COMPLETED, not 8"
[ "$(sacct_count sdnav-evaluate COMPLETED)" -eq "$evals" ] || fail "sacct: $(sacct_count sdnav-evaluate COMPLETED) evaluations COMPLETED, not $evals"
[ "$(sacct_count sdnav-figures COMPLETED)" -eq 1 ] || fail "sacct: the figures job did not complete"
ok "sacct: 8 training, $evals evaluation and 1 figures jobs COMPLETED"
diff -r "$work/local/tables" "$out/tables" >"$work/tables.diff" || fail "tables differ from the local run's: $(head -n 20 "$work/tables.diff")"
[ "$(ls "$out/tables" | wc -l)" -ge 5 ] || fail "too few tables: $(ls "$out/tables")"
for f in "$work/local"/figures/*.png; do [ -s "$out/figures/$(basename "$f")" ] || fail "figure $(basename "$f") missing"; done
for log in "$out"/logs/train_*.log; do grep -q "^== .*: job [0-9]*_[0-9]" "$log" || fail "$log has no job header"; done
[ "$(ls "$out"/logs/train_*.log | wc -l)" -eq 8 ] || fail "not one log per training task"
ok "tables equal the local run's byte for byte; per-task logs in logs/"

# --- a finished folder submits nothing ------------------------------------------------------------
"$sdnav" reproduce --budget tiny --out "$out" --scheduler slurm >"$work/again.out" 2>&1 || fail "second run: $(cat "$work/again.out")"
! grep -q "^submitted" "$work/again.out" || fail "a finished folder submitted: $(cat "$work/again.out")"
[ "$(sacct_count sdnav-train COMPLETED)" -eq 8 ] || fail "the second run ran training"
ok "a second run submits nothing"

# --- a failing task: named with its job id and log; then fixed and re-run --------------------------
cp "$out/runs/ddpg/seed_1/model.safetensors" "$work/model.backup"
printf 'not a model' >"$out/runs/ddpg/seed_1/model.safetensors"
rm "$out/eval/ENV-II/ddpg_seed1.json"
rc=0
"$sdnav" reproduce --budget tiny --out "$out" --scheduler slurm >"$work/fail.out" 2>"$work/fail.err" || rc=$?
[ "$rc" -eq 1 ] || fail "a failed task: exit $rc, expected 1: $(cat "$work/fail.err")"
msg=$(grep "^sdnav: error:" "$work/fail.err") || fail "no error line: $(cat "$work/fail.err")"
[[ "$msg" == *"eval ddpg_seed1 ENV-II: job "[0-9]*_0" FAILED"* ]] || fail "failure does not name the job: $msg"
[[ "$msg" == *"log $out/logs/eval_ddpg_seed1_ENV-II.log"* ]] || fail "failure does not name the log: $msg"
[[ "$msg" == *"1 dependent task(s) did not run"* ]] || fail "the figures job is not reported as not run: $msg"
ok "failed task reported: $msg"
cp "$work/model.backup" "$out/runs/ddpg/seed_1/model.safetensors"

# --- --no-wait, then a run that waits for what is queued ------------------------------------------
"$sdnav" reproduce --budget tiny --out "$out" --scheduler slurm --no-wait >"$work/nowait.out" 2>&1 || fail "--no-wait: $(cat "$work/nowait.out")"
grep -q "^submitted evaluate [0-9]* (1 task)" "$work/nowait.out" || fail "--no-wait did not resubmit the failed task: $(cat "$work/nowait.out")"
"$sdnav" reproduce --budget tiny --out "$out" --scheduler slurm >"$work/wait.out" 2>&1 || fail "waiting run: $(cat "$work/wait.out")"
! grep -q "^submitted" "$work/wait.out" || fail "the waiting run submitted again what was queued: $(cat "$work/wait.out")"
[ -e "$out/eval/ENV-II/ddpg_seed1.json" ] || fail "the queued evaluation did not finish"
diff -r "$work/local/tables" "$out/tables" >"$work/tables.diff" || fail "tables differ after the repair: $(head -n 20 "$work/tables.diff")"
ok "--no-wait, then a waiting run finished the work"
rm -rf "$work"
