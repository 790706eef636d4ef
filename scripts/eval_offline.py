"""Runs a set of direct requests through the offline step writer and the parser and counts the
requests whose goals are exactly the expected ones (or a question, where one is expected).

    python3 scripts/eval_offline.py data/eval/offline/requests_a.yaml [build/llmbt]
"""
import json
import os
import subprocess
import sys

import yaml

LLMBT = sys.argv[2] if len(sys.argv) > 2 else os.path.join(os.path.dirname(__file__), '..', 'build', 'llmbt')
DATA = os.path.join(os.path.dirname(__file__), '..', 'data')
reqs = yaml.safe_load(open(sys.argv[1]))
ok = 0; total = 0; fails = []
for r in reqs:
    total += 1
    scene = r['scene']
    out = subprocess.run([LLMBT, 'reason', '--map', scene, '--request', r['request'], '--llm', 'offline', '--no-ask'], capture_output=True, text=True)
    text = out.stdout + out.stderr
    want = r['goals']
    if want == ['QUESTION']:
        got = ['QUESTION'] if ('QUESTION' in text or 'Where' in text or '?' in text.split('\n',1)[-1]) and out.returncode != 0 or 'QUESTION' in text else ['steps']
    else:
        steps = '\n'.join(l for l in out.stdout.split('\n') if l[:1].isdigit())
        steps_file = os.path.join(os.environ.get('TMPDIR', '/tmp'), 'llmbt_offline_steps.txt')
        open(steps_file, 'w').write(steps + '\n')
        p = subprocess.run([LLMBT, 'parse', '--map', os.path.join(DATA, 'scenes', scene + '.xml'), '--steps', steps_file, '--json'], capture_output=True, text=True)
        try:
            j = json.loads(p.stdout); got = [g['text'] for g in j['goals']] if not j['errors'] else ['ERR'] + j['errors']
        except Exception:
            got = ['FAIL', text.strip()[:200]]
    if got == want: ok += 1
    else: fails.append((r['id'], r['request'], want, got, text.strip()[:300]))
print(f'{ok}/{total}')
for f in fails: print(f)
