#!/usr/bin/python3
"""Side-by-side timing of one SDDPG-NAV update: sdnav's core/ against the PyTorch and LibTorch anchors.

    /usr/bin/python3 tests/bench/compare_update.py --sdnav build/tools/sdnav \
        --libtorch /tmp/libtorch-bench/libtorch_update_bench --hidden 64 --updates 1000

Each engine runs twice, with N and 2N timed updates (same warm-up); the difference of the child
processes' CPU time (user + sys, getrusage) divided by N is the CPU time of one update, free of
start-up, imports and warm-up. CPU time, not wall time, because the machine may be shared: wall
time grows with other people's load, CPU time much less. Repeats keep the minimum. The wall-clock
numbers the engines print themselves are reported next to it.
"""
import argparse
import os
import resource
import subprocess
import sys

ANCHORS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "shared", "anchors")


def child_cpu_seconds():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def run(cmd):
    before = child_cpu_seconds()
    out = subprocess.run(cmd, check=True, capture_output=True, text=True).stdout
    cpu = child_cpu_seconds() - before
    wall = float(out.strip().splitlines()[-1].split()[-1])
    return cpu, wall


def measure(make_cmd, updates, repeats):
    best_cpu, best_wall = float("inf"), float("inf")
    for _ in range(repeats):
        cpu_short, wall_short = run(make_cmd(updates))
        cpu_long, wall_long = run(make_cmd(2 * updates))
        best_cpu = min(best_cpu, (cpu_long - cpu_short) / updates * 1e6)
        best_wall = min(best_wall, wall_short, wall_long)
    return best_cpu, best_wall


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sdnav", required=True, help="path of the built sdnav binary (one or more, comma separated)")
    ap.add_argument("--libtorch", default="/tmp/libtorch-bench/libtorch_update_bench")
    ap.add_argument("--anchors", default=ANCHORS)
    ap.add_argument("--hidden", type=int, default=64)
    ap.add_argument("--batch", type=int, default=128)
    ap.add_argument("--updates", type=int, default=1000)
    ap.add_argument("--repeats", type=int, default=2)
    args = ap.parse_args()
    h, b = args.hidden, args.batch
    engines = [
        ("pytorch", lambda n: ["/usr/bin/python3", os.path.join(args.anchors, "torch_update_bench.py"),
                               "--hidden", str(h), "--batch", str(b), "--updates", str(n)]),
        ("libtorch", lambda n: [args.libtorch, str(n), str(b), str(h), "1"]),
    ]
    for path in args.sdnav.split(","):
        engines.append((path, lambda n, path=path: [path, "bench", "update", "--hidden", str(h), "--batch", str(b),
                                                    "--updates", str(n)]))
    results = {}
    for name, make_cmd in engines:
        results[name] = measure(make_cmd, args.updates, args.repeats)
    libtorch_cpu = results["libtorch"][0]
    pytorch_cpu = results["pytorch"][0]
    print(f"hidden={h} batch={b} updates={args.updates} repeats={args.repeats} load={os.getloadavg()[0]:.1f}")
    print(f"{'engine':<48} {'cpu_us':>10} {'wall_us':>10} {'vs libtorch':>12} {'vs pytorch':>11}")
    for name, (cpu, wall) in results.items():
        print(f"{name:<48} {cpu:>10.1f} {wall:>10.1f} {cpu / libtorch_cpu:>12.3f} {cpu / pytorch_cpu:>11.3f}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
