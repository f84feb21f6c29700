#!/usr/bin/env python3
"""What the failing flights of an evaluation did: one line per failed mission and a count of the
kinds of failure, read from `sdnav eval --out R.json --trajectories DIR` (docs/evaluation.md).

  sdnav eval --model M --env ENV-II --scenes 2 --missions 30 --seed 778 --out r.json --trajectories r
  python3 tools/flight_report.py r.json r

Kinds: a collision with an obstacle is "top" when the UAV stopped on the obstacle's roof (its
altitude is the obstacle's height, inside its footprint): it descended onto an obstacle lower than
itself, which the horizontal rays cannot see. Any other collision is "unseen" when every range
finder read its full range on the step before the contact (the ground, say), else "seen"; a stray is a "stall near the goal" when it ends within --near metres of the goal, else
"hover in the open" when it ends slower than 1 m/step, else "wander".
"""
import argparse
import csv
import json
import math
import os
import sys


def read_trajectory(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def ranges(row):
    return [float(v) for k, v in row.items() if k.startswith('range_')]


def on_roof(obstacle, x, y, z, tolerance=1e-3):
    """Whether (x, y, z) lies on the obstacle's top face."""
    if abs(z - obstacle['height']) > tolerance:
        return False
    dx, dy = x - obstacle['x'], y - obstacle['y']
    if obstacle['shape'] == 'cylinder':
        return math.hypot(dx, dy) <= obstacle['radius'] + tolerance
    c, s = math.cos(obstacle.get('yaw', 0.0)), math.sin(obstacle.get('yaw', 0.0))
    u, v = c * dx + s * dy, -s * dx + c * dy  # in the box's own axes
    half = obstacle['half_size']
    return abs(u) <= half + tolerance and abs(v) <= half + tolerance


def active_obstacles(scene, step):
    """The obstacle set in force at `step` (a dynamic scene's sets each start at from_step)."""
    sets = [s for s in scene['obstacle_sets'] if s['from_step'] <= step]
    return sets[-1]['obstacles'] if sets else []


def classify(mission, rows, max_range, near, scene):
    if mission['outcome'] == 'collision':
        last = rows[-1]
        x, y, z = (float(last[k]) for k in ('x', 'y', 'z'))
        if mission.get('contact') == 'obstacle' and any(
                on_roof(o, x, y, z) for o in active_obstacles(scene, int(last['step']))):
            return 'collision obstacle top'
        before = rows[-2] if len(rows) > 1 else rows[-1]
        seen = min(ranges(before)) < max_range - 1e-6
        return f"collision {mission.get('contact', 'unknown')} {'seen' if seen else 'unseen'}"
    if mission['final_distance'] <= near:
        return 'stray: stall near the goal'
    return 'stray: hover in the open' if float(rows[-1]['speed']) < 1.0 else 'stray: wander'


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('result', help='the JSON of sdnav eval --out')
    p.add_argument('trajectories', help='the folder of sdnav eval --trajectories')
    p.add_argument('--near', type=float, default=50.0, help='m: a stray ending this close to the goal stalled there')
    p.add_argument('--quiet', action='store_true', help='only the counts')
    a = p.parse_args()
    try:
        with open(a.result) as f:
            result = json.load(f)
        max_range = result['env']['range_finder_max_range']
        kinds = {}
        for m in result['missions']:
            if m['outcome'] == 'success':
                continue
            folder = os.path.join(a.trajectories, 'scene_%02d' % m['scene'], 'mission_%03d' % m['mission'])
            path = os.path.join(folder, 'trajectory.csv')
            if not os.path.exists(path):
                continue  # beyond --trajectory-limit
            rows = read_trajectory(path)
            with open(os.path.join(folder, 'scene.json')) as f:
                scene = json.load(f)
            goal = scene['goal']
            kind = classify(m, rows, max_range, a.near, scene)
            kinds[kind] = kinds.get(kind, 0) + 1
            if a.quiet:
                continue
            last = rows[-1]
            nearest = [round(min(ranges(r))) for r in rows[-6:-1]]
            print(f"scene {m['scene']:2d} mission {m['mission']:3d}  {kind:32s} step {m['steps']:3d}  "
                  f"z {float(last['z']):5.1f} m (goal {goal[2]:5.1f})  v {float(last['speed']):4.1f}  "
                  f"climb {float(last['climb']):5.1f}  to goal {m['final_distance']:6.1f} m  "
                  f"nearest reading, last 5 steps {nearest}")
    except (OSError, KeyError, ValueError, IndexError) as e:
        sys.exit(f'flight_report.py: error: {e}')
    failed = sum(kinds.values())
    print(f"{failed} failed missions with trajectories of {len(result['missions'])}:")
    for kind, n in sorted(kinds.items(), key=lambda kv: -kv[1]):
        print(f"  {n:4d}  {kind}")


if __name__ == '__main__':
    main()
