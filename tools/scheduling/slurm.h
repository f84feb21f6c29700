// Jobs of the sdnav binary as Slurm job arrays, for `sdnav reproduce --scheduler slurm`
// (docs/cluster.md). The same jobs the local pool runs (tools/scheduling/job_pool.h), submitted with
// sbatch: one array per phase, each depending (afterok) on the phases before it, every task a line
// of a task file in DIR/slurm/ run by a small bash script written there. Everything a task needs is
// on its command line and in DIR, so a filesystem shared by the submit host and the nodes is the
// one requirement; no daemon of ours runs anywhere.
//
// What was submitted is kept in DIR/slurm/submitted.tsv, so a later run (or one after --no-wait)
// waits for tasks still queued or running instead of submitting them again. A task's outcome comes
// from DIR (the task script records its exit status there) and, for the reason it failed, from
// sacct (the accounting database, or the job-completion log where there is none).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tools/scheduling/job_pool.h"

namespace sdnav::tools {

struct SlurmOptions {
  std::string partition;  // sbatch --partition (empty: the cluster's default)
  std::string time;       // sbatch --time per task (empty: the partition's default)
  std::string account;    // sbatch --account
};

struct SlurmPhase {
  std::string name;        // train, evaluate, figures: job name sdnav-<name>, progress line
  std::vector<Job> jobs;   // the phase's work still missing; a job's label identifies it across runs
  WorkDone work_done;      // optional, for the ETA
  bool after_new_work = false;  // submitted only when an earlier phase has work (the figures job)
};

struct SlurmReport {
  bool anything_to_do = false;             // false: every phase was empty and nothing was queued
  std::vector<std::string> submitted;      // "train 12 (6 tasks)"
  std::vector<std::string> failed;         // "train sddpg_seed1: job 12_3 FAILED (exit 1:0), log PATH"
  int not_run = 0;                         // tasks that never started (a job they depend on failed)
  int stopped_by = 0;                      // a signal ended the wait early
};

// Submits what is missing (tasks queued or running from an earlier submission are waited for,
// not submitted again) and, unless no_wait, waits for all of it with a progress line on stderr.
// Throws with sbatch's own message when a submission is refused (an unknown partition, ...).
SlurmReport run_on_slurm(const std::filesystem::path& root, const std::vector<SlurmPhase>& phases,
                         const SlurmOptions& options, bool no_wait, bool show_progress, const StopSignal& stop = {});

// Throws naming the missing command when sbatch, squeue or sacct is not on PATH.
void require_slurm_commands();

}  // namespace sdnav::tools
