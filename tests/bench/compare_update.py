#!/usr/bin/python3
"""Side-by-side timing of one SDDPG-NAV update: sdnav's core/ against the PyTorch and LibTorch anchors.

    /usr/bin/python3 tests/bench/compare_update.py --sdnav build/tools/sdnav \
        --libtorch /tmp/libtorch-bench/libtorch_update_bench --hidden 64 --updates 1000 --agents sddpg,ddpg,td3

CPU time, not wall time, because the machine may be shared: wall time grows with other people's
load, CPU time much less. Each engine's CPU time of the timed loop alone is taken as directly as
it allows:
- sdnav prints it (cpu_us_per_update, thread CPU time around the timed loop);
- the PyTorch anchor runs unchanged in this interpreter's child with time.perf_counter replaced by
  time.thread_time (its single compute thread's CPU time);
- the LibTorch binary runs twice, with 1 and N timed updates; the difference of the child's CPU
  time (getrusage, user + sys) over N - 1 removes start-up and the 200 warm-up updates. (An earlier
  version differenced N and 2N updates: a run-to-run speed change of the shared host, up to 30 %
  here, then entered N times over and once gave a LibTorch update 2.6x faster than any single run.)
Repeats are interleaved, every engine once per round, so that a change of the host's speed
during the session reaches all engines alike; each engine keeps the median of its rounds, and the
speed ratios are the median of the per-round ratios. The wall-clock numbers the engines print
themselves are reported too.
"""
import argparse
import os
import resource
import statistics
import subprocess
import sys

ANCHORS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "anchors")


def child_cpu_seconds():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run(cmd):
    before = child_cpu_seconds()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    return child_cpu_seconds() - before, out


def last_value(out, key):
    values = [float(line.split()[-1]) for line in out.splitlines() if line.split() and line.split()[0] == key]
    return values[-1]


PYTORCH_WITH_CPU_CLOCK = (
    "import runpy, sys, time; time.perf_counter = time.thread_time; "
    "sys.argv = sys.argv[1:]; runpy.run_path(sys.argv[0], run_name='__main__')")


def measure_pytorch(script, h, b, n):
    _, out = run(["/usr/bin/python3", "-c", PYTORCH_WITH_CPU_CLOCK, script, "--hidden", str(h), "--batch", str(b),
                  "--updates", str(n)])
    return last_value(out, "torch_update_us_per_update"), None


def measure_libtorch(binary, h, b, n):
    cpu_start, _ = run([binary, "1", str(b), str(h), "1"])
    cpu_full, out = run([binary, str(n), str(b), str(h), "1"])
    return (cpu_full - cpu_start) / (n - 1) * 1e6, last_value(out, "libtorch_update_us_per_update")


def measure_sdnav(binary, h, b, n, agent=None):
    cmd = [binary, "bench", "update", "--hidden", str(h), "--batch", str(b), "--updates", str(n)]
    if agent:  # "sddpg" or "sddpg --critic-norm layer_norm": the agent word, then its own flags
        word, *flags = agent.split()
        cmd += ["--agent", word, *flags]
    _, out = run(cmd)
    return last_value(out, "cpu_us_per_update"), last_value(out, "us_per_update")


def median_or_nan(values):
    values = list(values)
    return statistics.median(values) if values else float("nan")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sdnav", required=True, help="path of the built sdnav binary (one or more, comma separated)")
    ap.add_argument("--libtorch", default="/tmp/libtorch-bench/libtorch_update_bench")
    ap.add_argument("--anchors", default=ANCHORS)
    ap.add_argument("--hidden", type=int, default=64)
    ap.add_argument("--batch", type=int, default=128)
    ap.add_argument("--updates", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--agents", default="",
                    help="also time nets::Agent::update (sdnav bench update --agent X) for these, comma separated; "
                         "an entry may carry bench flags after its word: 'sddpg --critic-norm layer_norm'")
    args = ap.parse_args()
    if args.updates < 2:
        ap.error("--updates must be at least 2 (LibTorch's CPU time is the difference of 1 and N updates)")
    h, b = args.hidden, args.batch
    script = os.path.join(args.anchors, "torch_update_bench.py")
    n, r = args.updates, args.repeats
    engines = {
        "pytorch": lambda: measure_pytorch(script, h, b, n),
        "libtorch": lambda: measure_libtorch(args.libtorch, h, b, n),
    }
    for path in args.sdnav.split(","):
        engines[path] = lambda path=path: measure_sdnav(path, h, b, n)
        for agent in filter(None, args.agents.split(",")):
            engines[f"{path} --agent {agent}"] = lambda path=path, agent=agent: measure_sdnav(path, h, b, n, agent)
    rounds = [{name: measure() for name, measure in engines.items()} for _ in range(r)]
    print(f"hidden={h} batch={b} updates={args.updates} repeats={args.repeats} "
          f"load={' '.join(f'{x:.1f}' for x in os.getloadavg())}")
    print(f"{'engine':<52} {'cpu_us':>10} {'wall_us':>10} {'x libtorch (cpu)':>17} {'x libtorch (wall)':>18}")
    for name in engines:
        cpu = statistics.median(rd[name][0] for rd in rounds)
        speed_cpu = statistics.median(rd["libtorch"][0] / rd[name][0] for rd in rounds)
        timed = [rd for rd in rounds if rd[name][1] is not None]  # PyTorch reports no wall time here
        wall = median_or_nan(rd[name][1] for rd in timed)
        speed_wall = median_or_nan(rd["libtorch"][1] / rd[name][1] for rd in timed)
        print(f"{name:<52} {cpu:>10.1f} {wall:>10.1f} {speed_cpu:>17.2f} {speed_wall:>18.2f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
