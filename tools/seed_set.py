#!/usr/bin/env python3
"""Train one configuration on a set of seeds and evaluate every final model: the unit of evidence
for a learning claim (docs/results.md). Re-running skips seeds already trained and evaluated.

  python3 tools/seed_set.py --out runs/recipe --algo sddpg --seeds 10-14 --episodes 1000 \
      --set env.range_finder_beam_depth=30 --set agent.epsilon_min=0.05

--set takes a dotted config key and a JSON value (strings may be bare). Evaluation uses
--eval-seed (777 by default: a tuning seed, never the protocol's 1000) unless told otherwise.
--eval-density 0.4,0.8 flies every model in its training world at each density (0.8 is ENV-II's),
so a candidate is judged in the dense world too; the default is the training world alone.
--eval-env ENV-III flies every model in presets too (`sdnav eval --env`), e.g. the large world.
--against DIR pairs the seeds with another seed set's (same seeds, same evaluation) and prints
the mean paired difference of success and on how many seeds this set is higher. The last line is
the seeds' mean training success (100-episode moving average): its peak, where, and its end.
"""
import argparse
import concurrent.futures as cf
import csv
import json
import os
import statistics
import subprocess
import sys


def parse_seeds(text):
    seeds = []
    for part in text.split(','):
        if '-' in part:
            lo, hi = part.split('-')
            seeds += range(int(lo), int(hi) + 1)
        else:
            seeds.append(int(part))
    return seeds


def apply_set(config, assignment):
    key, _, value = assignment.partition('=')
    try:
        parsed = json.loads(value)
    except json.JSONDecodeError:
        parsed = value
    node = config
    parts = key.split('.')
    for p in parts[:-1]:
        node = node.setdefault(p, {})
    node[parts[-1]] = parsed


def run(cmd, log):
    with open(log, 'a') as f:
        f.write('$ ' + ' '.join(cmd) + '\n')
        f.flush()
        r = subprocess.run(cmd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)} failed ({r.returncode}); see {log}")


def one_seed(a, seed, config_path):
    d = os.path.join(a.out, f'seed-{seed}')
    os.makedirs(d, exist_ok=True)
    log = os.path.join(d, 'log.txt')
    if not os.path.exists(os.path.join(d, 'model.safetensors')):
        run([a.sdnav, 'train', '--algo', a.algo, '--config', config_path, '--seed', str(seed),
             '--episodes', str(a.episodes), '--out', d, '--resume'], log)
    results = {}
    for density in a.eval_density:
        suffix = '' if density is None else f'-d{density:g}'
        result = os.path.join(d, f'eval-{a.eval_seed}{suffix}.json')
        if not os.path.exists(result):
            extra = [] if density is None else ['--density', f'{density:g}']
            run([a.sdnav, 'eval', '--model', os.path.join(d, 'model.safetensors'), '--config', config_path,
                 '--scenes', str(a.eval_scenes), '--missions', str(a.eval_missions), '--seed', str(a.eval_seed),
                 '--out', result, '--quiet'] + extra, log)
        results[density] = result
    for preset in a.eval_env:
        result = os.path.join(d, f'eval-{a.eval_seed}-{preset}.json')
        if not os.path.exists(result):
            run([a.sdnav, 'eval', '--model', os.path.join(d, 'model.safetensors'), '--env', preset,
                 '--scenes', str(a.eval_scenes), '--missions', str(a.eval_missions), '--seed', str(a.eval_seed),
                 '--out', result, '--quiet'], log)
        results[preset] = result
    return seed, d, results


def summarise(seed, d, results):
    worlds = {}
    for density, result in results.items():
        r = json.load(open(result))['summary']
        worlds[density] = {**{k: r[k]['rate'] for k in ('success', 'collision', 'stray')},
                           'path': r.get('mean_path_length')}
    with open(os.path.join(d, 'episodes.csv')) as f:
        rows = list(csv.DictReader(f))
    last = rows[-200:]
    train_success = sum(row['outcome'] == 'success' for row in last) / max(1, len(last))
    return {'seed': seed, 'worlds': worlds, 'train_success_last200': train_success}


def paired_difference(rows, other_dir, world):
    """Mean success difference to another seed set on the seeds both have, and seeds higher."""
    with open(os.path.join(other_dir, 'summary.json')) as f:
        other = {r['seed']: r['worlds'].get(world) for r in json.load(f)}
    pairs = [(r['worlds'][k]['success'], other[r['seed']]['success']) for r in rows
             for k in r['worlds'] if world_name(k) == world and other.get(r['seed'])]
    if not pairs:
        return f'no seed in common in the {world}'
    diffs = [x - y for x, y in pairs]
    return (f"paired Δ {100*statistics.mean(diffs):+.1f} points over {len(pairs)} seeds, "
            f"higher on {sum(d > 0 for d in diffs)}/{len(pairs)}")


def world_name(density):
    if isinstance(density, str):
        return density  # a preset
    return 'training world' if density is None else f'density {density:g}'


def parse_args():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument('--sdnav', default=os.environ.get('SDNAV', 'build/tools/sdnav'))
    p.add_argument('--out', required=True)
    p.add_argument('--algo', default='sddpg')
    p.add_argument('--base', help='config file to start from (default: sdnav config --algo ALGO)')
    p.add_argument('--set', action='append', default=[])
    p.add_argument('--seeds', default='10-14')
    p.add_argument('--episodes', type=int, default=1000)
    p.add_argument('--jobs', type=int, default=2)
    p.add_argument('--eval-scenes', type=int, default=4)
    p.add_argument('--eval-missions', type=int, default=50)
    p.add_argument('--eval-seed', type=int, default=777)
    p.add_argument('--against', help='another seed set folder to compare with, seed by seed')
    p.add_argument('--eval-env', default='', help='comma-separated presets to fly every model in too')
    p.add_argument('--eval-density', default='',
                   help='comma-separated densities to fly every model at (default: the training world only)')
    a = p.parse_args()
    a.eval_density = [float(x) for x in a.eval_density.split(',')] if a.eval_density else [None]
    a.eval_env = [x for x in a.eval_env.split(',') if x]
    return a


def write_config(a):
    """The seed set's config.json (refused when the folder holds another), checked by sdnav config."""
    if a.base:
        config = json.load(open(a.base))
    else:
        config = json.loads(subprocess.check_output([a.sdnav, 'config', '--algo', a.algo]))
    for s in a.set:
        apply_set(config, s)
    config_path = os.path.join(a.out, 'config.json')
    text = json.dumps(config, indent=2) + '\n'
    if os.path.exists(config_path) and open(config_path).read() != text:
        sys.exit(f'seed_set: {config_path} holds another configuration; use another --out')
    with open(config_path, 'w') as f:
        f.write(text)
    subprocess.run([a.sdnav, 'config', '--config', config_path], check=True, stdout=subprocess.DEVNULL)
    return config_path


def training_curve(a):
    """The seeds' mean training success, 100-episode moving average: its peak, where, and its end."""
    runs = []
    for seed in parse_seeds(a.seeds):
        with open(os.path.join(a.out, f'seed-{seed}', 'episodes.csv')) as f:
            runs.append([row['outcome'] == 'success' for row in csv.DictReader(f)])
    n = min(len(r) for r in runs)
    mean = [sum(r[i] for r in runs) / len(runs) for i in range(n)]
    window = min(100, n)
    moving = [sum(mean[i - window + 1:i + 1]) / window for i in range(window - 1, n)]
    peak = max(moving)
    return (f"training success (seed mean, {window}-episode average): peak {100*peak:.1f} % at episode "
            f"{moving.index(peak) + window}, last {100*moving[-1]:.1f} %")


def report(a, rows):
    print(f"{a.out}: {a.algo}, {a.episodes} episodes, eval {a.eval_scenes}x{a.eval_missions} seed {a.eval_seed}")
    for density in a.eval_density + a.eval_env:
        print(f" {world_name(density)}:")
        for r in rows:
            w = r['worlds'][density]
            print(f"  seed {r['seed']:>3}: success {100*w['success']:5.1f} %  collision {100*w['collision']:5.1f} %  "
                  f"stray {100*w['stray']:5.1f} %  (training, last 200: {100*r['train_success_last200']:5.1f} %)")
        s = [r['worlds'][density]['success'] for r in rows]
        c = [r['worlds'][density]['collision'] for r in rows]
        st = [r['worlds'][density]['stray'] for r in rows]
        paths = [p for p in (r['worlds'][density]['path'] for r in rows) if p is not None and p == p]
        sd = statistics.stdev(s) if len(s) > 1 else 0.0
        path = f", path {statistics.mean(paths):.0f} m" if paths else ""
        print(f"  mean success {100*statistics.mean(s):.1f} % (sd {100*sd:.1f}), min {100*min(s):.1f}, "
              f"max {100*max(s):.1f}; collision {100*statistics.mean(c):.1f}, stray {100*statistics.mean(st):.1f}{path}")
        print(f"  row: {', '.join(f'{100*x:g}' for x in s)} | {100*statistics.mean(s):.1f} ± {100*sd:.1f} | "
              f"{100*statistics.mean(c):.0f} / {100*statistics.mean(st):.0f}")
        if a.against:
            print(f"  against {a.against}: {paired_difference(rows, a.against, world_name(density))}")
    print(' ' + training_curve(a))


def main():
    a = parse_args()
    os.makedirs(a.out, exist_ok=True)
    config_path = write_config(a)
    rows = []
    with cf.ThreadPoolExecutor(a.jobs) as pool:
        for fut in cf.as_completed([pool.submit(one_seed, a, s, config_path) for s in parse_seeds(a.seeds)]):
            rows.append(summarise(*fut.result()))
    rows.sort(key=lambda r: r['seed'])
    with open(os.path.join(a.out, 'summary.json'), 'w') as f:
        json.dump([{**r, 'worlds': {world_name(k): v for k, v in r['worlds'].items()}} for r in rows], f, indent=1)
    report(a, rows)


if __name__ == '__main__':
    main()
