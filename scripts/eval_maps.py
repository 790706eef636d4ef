#!/usr/bin/env python3
"""Runs the tasks of a set of hand-written maps (data/eval/maps/tasks.yaml) through
`llmbt run --json`, each with RUNS random disturbances (seeds 1..RUNS), and judges each run
against the task's expectation:

  expect: success      the run must end in success;
  expect: unachievable the run must say it cannot be done: verdict unachievable or
                       conflicting_goals, or the goals refused as bad input (exit 2).

Prints every run that does not match and a summary per map and in all.

    scripts/eval_maps.py [--runs 10] [--set data/eval/maps] [-- EXTRA LLMBT RUN OPTIONS]
"""
import argparse, collections, json, os, subprocess, sys

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
cli = argparse.ArgumentParser()
cli.add_argument('--runs', type=int, default=10, help='random disturbances per task (seeds 1..N)')
cli.add_argument('--set', default=os.path.join(ROOT, 'data', 'eval', 'maps'))
cli.add_argument('--llmbt', default=os.path.join(ROOT, 'build', 'llmbt'))
argv = sys.argv[1:]
extra = argv[argv.index('--') + 1:] if '--' in argv else []
args = cli.parse_args(argv[:argv.index('--')] if '--' in argv else argv)

tasks = yaml.safe_load(open(os.path.join(args.set, 'tasks.yaml')))
tally = collections.defaultdict(lambda: [0, 0])  # map -> [matched, runs]
for task in tasks:
    path = os.path.join(args.set, task['map'])
    for seed in range(1, args.runs + 1):
        cmd = [args.llmbt, 'run', '--scene', path, '--goals', task['goals'], '--disturb', 'random',
               '--seed', str(seed), '--json'] + extra
        r = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
        if r.returncode == 2:
            status, reason, disturbances = 'refused', r.stderr.strip(), []
        else:
            try:
                j = json.loads(r.stdout)
                status, reason, disturbances = j['status'], j['reason'], j['disturbances']
            except (ValueError, KeyError):
                status, reason, disturbances = 'crash', r.stderr.strip()[-200:], []
        if task['expect'] == 'success':
            matched = status == 'success'
        else:
            matched = status in ('unachievable', 'conflicting_goals', 'refused')
        tally[task['map']][1] += 1
        tally[task['map']][0] += matched
        if not matched:
            print(f"MISS {task['map']} | {task['goals']} | expect {task['expect']} | seed {seed} | "
                  f"{status} | {disturbances} | {reason[:220]}")
for name, (ok, n) in sorted(tally.items()):
    print(f'{name}: {ok}/{n}')
ok = sum(v[0] for v in tally.values())
n = sum(v[1] for v in tally.values())
print(f'{ok} passed, {n - ok} failed')
