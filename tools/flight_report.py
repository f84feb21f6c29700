#!/usr/bin/env python3
"""What the failing flights of an evaluation did: one line per failed mission and a count of the
kinds of failure, read from `sdnav eval --out R.json --trajectories DIR` (docs/evaluation.md);
with --draw, their paths as top views in one PNG (drawn by `sdnav figures --flights`).

  sdnav eval --model M --env ENV-II --scenes 2 --missions 30 --seed 778 --out r.json --trajectories r
  python3 tools/flight_report.py r.json r
  python3 tools/flight_report.py r.json r --draw failures.png --sdnav build/tools/sdnav

Kinds: a collision with an obstacle is "top" when the UAV stopped on the obstacle's roof (its
altitude is the obstacle's height, inside its footprint): it descended onto an obstacle lower than
itself, which the horizontal rays cannot see. Any other collision is "unseen" when every range
finder read its full range on the step before the contact (the ground, say), else "seen". A stray is
  "stall near the goal"          when it ends within --near metres of the goal;
  "stuck at a local minimum"     when over its last --window steps the UAV kept moving (at least
                                 1 m/step on average) with an obstacle in sight, yet stayed within
                                 --stuck-radius metres of one point: a potential field's trap in
                                 front of a concave obstacle (a dead end, a courtyard's wall);
  "hover at an obstacle"         when it ends slower than 1 m/step with an obstacle in sight,
  "hover in the open"            or with none;
  "wander"                       otherwise.
"""
import argparse
import csv
import json
import math
import os
import subprocess
import sys


def read_trajectory(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def ranges(row):
    return [float(v) for k, v in row.items() if k.startswith('range_')]


def position(row):
    return float(row['x']), float(row['y'])


def stuck(rows, max_range, window, radius):
    """Moving, seeing an obstacle, and going nowhere over the last `window` steps."""
    last = rows[-window:]
    if len(last) < window:
        return False
    points = [position(r) for r in last]
    cx = sum(p[0] for p in points) / len(points)
    cy = sum(p[1] for p in points) / len(points)
    spread = max(math.hypot(x - cx, y - cy) for x, y in points)
    moving = sum(float(r['speed']) for r in last) / len(last) >= 1.0
    sees = any(min(ranges(r)) < max_range - 1e-6 for r in last)
    return spread <= radius and moving and sees


def on_roof(obstacle, x, y, z, tolerance=1e-3):
    """Whether (x, y, z) lies on the obstacle's top face."""
    if abs(z - obstacle['height']) > tolerance:
        return False
    dx, dy = x - obstacle['x'], y - obstacle['y']
    if obstacle['shape'] == 'cylinder':
        return math.hypot(dx, dy) <= obstacle['radius'] + tolerance
    c, s = math.cos(obstacle.get('yaw', 0.0)), math.sin(obstacle.get('yaw', 0.0))
    u, v = c * dx + s * dy, -s * dx + c * dy  # in the box's or the wall's own axes
    if obstacle['shape'] == 'wall':
        half_u, half_v = obstacle['half_length'], obstacle['half_width']
    else:
        half_u = half_v = obstacle['half_size']
    return abs(u) <= half_u + tolerance and abs(v) <= half_v + tolerance


def active_obstacles(scene, step):
    """The obstacle set in force at `step` (a dynamic scene's sets each start at from_step)."""
    sets = [s for s in scene['obstacle_sets'] if s['from_step'] <= step]
    return sets[-1]['obstacles'] if sets else []


def classify(mission, rows, max_range, args, scene):
    if mission['outcome'] == 'collision':
        last = rows[-1]
        x, y, z = (float(last[k]) for k in ('x', 'y', 'z'))
        if mission.get('contact') == 'obstacle' and any(
                on_roof(o, x, y, z) for o in active_obstacles(scene, int(last['step']))):
            return 'collision obstacle top'
        before = rows[-2] if len(rows) > 1 else rows[-1]
        seen = min(ranges(before)) < max_range - 1e-6
        return f"collision {mission.get('contact', 'unknown')} {'seen' if seen else 'unseen'}"
    if mission['final_distance'] <= args.near:
        return 'stray: stall near the goal'
    if stuck(rows, max_range, args.window, args.stuck_radius):
        return 'stray: stuck at a local minimum'
    if float(rows[-1]['speed']) < 1.0:
        sees = min(ranges(rows[-1])) < max_range - 1e-6
        return 'stray: hover at an obstacle' if sees else 'stray: hover in the open'
    return 'stray: wander'


def draw(failures, series, args):
    """One top view per failed flight (at most 12), titled with its kind."""
    shown = failures[:12]
    command = [args.sdnav, 'figures', '--out', args.draw, '--series', series,
               '--title', f'{len(shown)} of {len(failures)} failed flights', '--flights']
    command += [folder for folder, _ in shown]
    command += ['--labels'] + [label for _, label in shown]
    done = subprocess.run(command, capture_output=True, text=True)
    if done.returncode != 0:
        raise OSError(f"{args.sdnav} figures failed: {done.stderr.strip()}")


def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('result', help='the JSON of sdnav eval --out')
    p.add_argument('trajectories', help='the folder of sdnav eval --trajectories')
    p.add_argument('--near', type=float, default=50.0, help='m: a stray ending this close to the goal stalled there')
    p.add_argument('--window', type=int, default=100, help='steps: the end of a flight the stuck test looks at')
    p.add_argument('--stuck-radius', type=float, default=150.0,
                   help='m: a stray that stayed this close to one point over --window steps is stuck')
    p.add_argument('--quiet', action='store_true', help='only the counts')
    p.add_argument('--draw', metavar='PNG', help='draw the failed flights (up to 12) into this PNG')
    p.add_argument('--sdnav', default='sdnav', help='the sdnav binary that draws them (default: sdnav on PATH)')
    a = p.parse_args()
    if a.window < 1 or not a.stuck_radius > 0:
        p.error('--window must be >= 1 and --stuck-radius > 0')
    return a


def classify_failures(result, a):
    """Each failed mission with a trajectory, classified (and, unless --quiet, printed)."""
    max_range = result['env']['range_finder_max_range']
    kinds = {}
    failures = []  # (folder, label) of every failed mission with a trajectory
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
        kind = classify(m, rows, max_range, a, scene)
        kinds[kind] = kinds.get(kind, 0) + 1
        failures.append((folder, f"scene {m['scene']} mission {m['mission']}: {kind}"))
        if not a.quiet:
            last = rows[-1]
            nearest = [round(min(ranges(r))) for r in rows[-6:-1]]
            print(f"scene {m['scene']:2d} mission {m['mission']:3d}  {kind:32s} step {m['steps']:3d}  "
                  f"z {float(last['z']):5.1f} m (goal {scene['goal'][2]:5.1f})  v {float(last['speed']):4.1f}  "
                  f"climb {float(last['climb']):5.1f}  to goal {m['final_distance']:6.1f} m  "
                  f"nearest reading, last 5 steps {nearest}")
    return kinds, failures


def main():
    a = parse_args()
    try:
        with open(a.result) as f:
            result = json.load(f)
        kinds, failures = classify_failures(result, a)
        if a.draw and failures:
            draw(failures, result.get('series', 'uav'), a)
    except (OSError, KeyError, ValueError, IndexError) as e:
        sys.exit(f'flight_report.py: error: {e}')
    print(f"{sum(kinds.values())} failed missions with trajectories of {len(result['missions'])}:")
    for kind, n in sorted(kinds.items(), key=lambda kv: -kv[1]):
        print(f"  {n:4d}  {kind}")
    if a.draw:
        print(a.draw if failures else f"{a.draw}: not drawn (no failed flight)")


if __name__ == '__main__':
    main()
