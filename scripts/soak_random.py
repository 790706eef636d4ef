#!/usr/bin/env python3
"""Soak test of BTs Update on the simulator: random goal sets (1-3 `On` goals over the
movable objects and the places of the scenes: slots, surfaces, layers, furniture, and
containers for a mobile robot) with one random disturbance each, run through
`llmbt run --json`; prints every run that does not end in success and a summary.

    scripts/soak_random.py SEED RUNS [--scene NAME_OR_MAP.xml ...] [-- EXTRA LLMBT RUN OPTIONS]
    scripts/soak_random.py 1 300
    scripts/soak_random.py 1 100 --scene cargo_sorting -- --perception camera
    scripts/soak_random.py 1 500 --scene tests/data/maps/*.xml
"""
import argparse, json, os, random, subprocess, sys
import xml.etree.ElementTree as ET

cli = argparse.ArgumentParser()
cli.add_argument('seed', type=int, nargs='?', default=0)
cli.add_argument('runs', type=int, nargs='?', default=200)
cli.add_argument('--scene', nargs='+', action='extend',
                 help='shipped scene names or paths of schema-v1 maps (default: both shipped)')
argv = sys.argv[1:]
extra = argv[argv.index('--') + 1:] if '--' in argv else []  # more `llmbt run` options
args = cli.parse_args(argv[:argv.index('--')] if '--' in argv else argv)

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DATA = os.path.join(ROOT, 'data')
LLMBT = os.environ.get('LLMBT_BIN', os.path.join(ROOT, 'build', 'llmbt'))  # another build's binary
random.seed(args.seed)
scenes = {}
for sc in args.scene or ['cargo_sorting','household_service']:
    path = sc if sc.endswith('.xml') else os.path.join(DATA, 'scenes', sc + '.xml')
    root = ET.parse(path).getroot()
    mobile = root.find('robot').get('kind') == 'mobile_manipulator'
    objs = [(o.get('id'), o.get('category', '')) for o in root.iter('object')]
    kinds = ('slot', 'surface', 'layer', 'furniture') + (('container',) if mobile else ())
    locs = [(l.get('id'), l.get('kind')) for l in root.iter('location') if l.get('kind') in kinds]
    scenes[sc] = (objs, locs)
fails=0; n=0; kinds={}
for i in range(args.runs):
    sc=random.choice(list(scenes))
    objs,locs=scenes[sc]
    movable=[o for o,c in objs if c!='obstacle']
    places=[l for l,k in locs]
    k=random.randint(1,3)
    chosen=random.sample(movable,k)
    k=min(k,len(places))
    chosen=chosen[:k]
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
