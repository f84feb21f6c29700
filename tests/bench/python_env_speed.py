#!/usr/bin/env python3
"""Steps per second of the sdnav Python module: sdnav.UavEnv stepped in a Python loop against
sdnav.VectorEnv(64) (one call steps 64 worlds in C++), with random actions and autoreset, and
optionally with a policy in the loop. A benchmark, not a test: docs/python.md quotes its output.

    PYTHONPATH=build/tools/python /usr/bin/python3 tests/bench/python_env_speed.py --steps 64000

Rates count world steps (a VectorEnv(64) call is 64). CPU rates use this process's CPU time, which
on a shared machine shows what the wall clock loses to other work; with two Python threads the
CPU time adds up over both, so compare wall rates there. Median of --repeats runs.
"""
import argparse
import statistics
import threading
import time

import numpy as np

import sdnav


def timed(run):
    wall, cpu = time.perf_counter(), time.process_time()
    steps = run()
    return steps / (time.perf_counter() - wall), steps / (time.process_time() - cpu)


def single_env_loop(preset, steps, policy_name=None):
    env = sdnav.UavEnv(preset)
    actions = np.random.default_rng(0).uniform(-1, 1, (steps, sdnav.ACTION_SIZE)).astype(np.float32)
    policy = make_policy(policy_name, env)

    def run():
        obs, _ = env.reset(seed=0)
        for t in range(steps):
            action = actions[t] if policy is None else policy(obs)
            obs, _, terminated, truncated, _ = env.step(action)
            if terminated or truncated:
                obs, _ = env.reset()
                if policy is not None:
                    policy.reset()
        return steps
    return run


def vector_env_loop(preset, n, steps, policy_name=None):
    vec = sdnav.VectorEnv(n, preset)
    calls = max(1, steps // n)
    actions = np.random.default_rng(0).uniform(-1, 1, (calls, n, sdnav.ACTION_SIZE)).astype(np.float32)
    policy = make_policy(policy_name, vec)

    def run():
        obs, _ = vec.reset(seed=0)
        for t in range(calls):
            obs, _, terminated, truncated, _ = vec.step(actions[t] if policy is None else policy(obs))
            if policy is not None:
                policy.reset(terminated | truncated)
        return calls * n
    return run


def two_threads_loop(preset, n, steps):
    """Two VectorEnv(n / 2), each stepped by its own Python thread: the GIL is released while the
    worlds step, so this is what a second core can add."""
    halves = [vector_env_loop(preset, n // 2, steps // 2) for _ in range(2)]
    return lambda: in_threads(halves)


def in_threads(runs):
    """Runs each of `runs` in a Python thread of its own, all at once; the world steps of all."""
    done = []
    threads = [threading.Thread(target=lambda run=run: done.append(run())) for run in runs]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    return sum(done)


def thread_scaling(preset, steps, repeats, sizes):
    """Two independent loops in two Python threads against the same two loops one after the other
    in one thread: the wall-clock ratio of their rates (2.0 on two free cores, 1.0 no gain)."""
    print("| loop (each thread its own env) | one thread: steps/s (wall) | two threads: steps/s (wall) | ratio |")
    print("|---|---:|---:|---:|")
    cases = [("UavEnv, Python loop", lambda: single_env_loop(preset, steps))]
    cases += [(f"VectorEnv({n})", lambda n=n: vector_env_loop(preset, n, steps)) for n in sizes]
    for label, make in cases:
        runs = [make(), make()]
        serial = statistics.median(timed(lambda: runs[0]() + runs[1]())[0] for _ in range(repeats))
        parallel = statistics.median(timed(lambda: in_threads(runs))[0] for _ in range(repeats))
        print(f"| {label} | {serial:,.0f} | {parallel:,.0f} | {parallel / serial:.2f} |", flush=True)


def make_policy(name, env):
    if name is None:
        return None
    if name.endswith(".safetensors"):
        return sdnav.load_policy(name, env)
    return sdnav.baseline_policy(name, env)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", default="ENV-I")
    parser.add_argument("--steps", type=int, default=64000, help="world steps per measurement")
    parser.add_argument("--n", type=int, default=64, help="worlds of the VectorEnv")
    parser.add_argument("--two-threads", action="store_true",
                        help="also measure two VectorEnv(n / 2) stepped from two Python threads")
    parser.add_argument("--policy", action="append", default=[],
                        help="also measure with this policy acting (apf, straight or a model file); repeatable")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--thread-scaling", type=int, nargs="*", metavar="N",
                        help="instead: two loops in two Python threads against one thread, for UavEnv and "
                             "VectorEnv(N) of each N given (docs/python.md, Threads)")
    args = parser.parse_args()
    if args.thread_scaling is not None:
        thread_scaling(args.preset, args.steps, args.repeats, args.thread_scaling)
        return

    cases = [("UavEnv, Python loop", None, single_env_loop(args.preset, args.steps)),
             (f"VectorEnv({args.n})", None, vector_env_loop(args.preset, args.n, args.steps))]
    if args.two_threads:
        cases.append((f"2 x VectorEnv({args.n // 2}), 2 Python threads", None,
                      two_threads_loop(args.preset, args.n, args.steps)))
    for name in args.policy:
        cases.append(("UavEnv, Python loop", name, single_env_loop(args.preset, args.steps, name)))
        cases.append((f"VectorEnv({args.n})", name, vector_env_loop(args.preset, args.n, args.steps, name)))

    print(f"| {args.preset}, {args.steps} world steps | actions | steps/s (wall) | steps/s (CPU) |")
    print("|---|---|---:|---:|")
    for label, policy, run in cases:
        rates = [timed(run) for _ in range(args.repeats)]
        wall = statistics.median(r[0] for r in rates)
        cpu = statistics.median(r[1] for r in rates)
        print(f"| {label} | {policy or 'random'} | {wall:,.0f} | {cpu:,.0f} |", flush=True)


if __name__ == "__main__":
    main()
