#!/usr/bin/env python3
"""Soak test of BTs Update on the simulator: random goal sets (1-3 `On` goals over the
movable objects and places of both shipped scenes) with one random disturbance each, run
through `llmbt run --json`; prints every run that does not end in success and a summary.

    scripts/soak_random.py SEED RUNS [--scene cargo_sorting] [-- EXTRA LLMBT RUN OPTIONS]
    scripts/soak_random.py 1 300
    scripts/soak_random.py 1 100 --scene cargo_sorting -- --perception camera
"""
import argparse, json, os, random, re, subprocess, sys

cli = argparse.ArgumentParser()
cli.add_argument('seed', type=int, nargs='?', default=0)
cli.add_argument('runs', type=int, nargs='?', default=200)
cli.add_argument('--scene', choices=['cargo_sorting', 'household_service'], action='append')
argv = sys.argv[1:]
extra = argv[argv.index('--') + 1:] if '--' in argv else []  # more `llmbt run` options
args = cli.parse_args(argv[:argv.index('--')] if '--' in argv else argv)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, 'data')
LLMBT = os.path.join(ROOT, 'build', 'llmbt')
random.seed(args.seed)
scenes = {}
for sc in args.scene or ['cargo_sorting','household_service']:
    x=open(os.path.join(DATA, 'scenes', sc + '.xml')).read()
    objs=re.findall(r'<object id="([a-z0-9_]+)"[^>]*category="(\w+)"',x)
    locs=re.findall(r'<location id="([a-z0-9_]+)"[^>]*kind="(\w+)"',x)
    scenes[sc]=(objs,locs)
fails=0; n=0; kinds={}
for i in range(args.runs):
    sc=random.choice(list(scenes))
    objs,locs=scenes[sc]
    movable=[o for o,c in objs if c!='obstacle']
    places=[l for l,k in locs if k in ('slot','surface','layer','furniture')]
    k=random.randint(1,3)
    chosen=random.sample(movable,k)
    dests=random.sample(places,k)
    goals='; '.join(f'On({o}, {d})' for o,d in zip(chosen,dests))
    seed=random.randint(1,10**6)
    r=subprocess.run([LLMBT,'run','--scene',sc,'--goals',goals,'--disturb','random','--seed',str(seed),'--json']+extra,capture_output=True,text=True)
    n+=1
    try: j=json.loads(r.stdout)
    except Exception:
        print('NOJSON',sc,goals,seed,r.stderr.strip()); fails+=1; continue
    kinds[j['status']]=kinds.get(j['status'],0)+1
    if j['status']!='success':
        fails+=1
        print(j['status'],sc,'|',goals,'|',j['disturbances'],'|',seed,'|',j['reason'][:200])
print('runs',n,'fails',fails,kinds)
