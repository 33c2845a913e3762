# Splits a complete sweep folder into N shard folders the way --shard K/N slices the jobs (round
# robin over the job order: scenario, algorithm, run), each with the sweep's sweep.json, to time
# `auvplan merge` over the full suite's shards.  usage: python3 scripts/split_sweep.py SWEEP_DIR N OUT_DIR
import json, os, shutil, sys
src, n, out = sys.argv[1], int(sys.argv[2]), sys.argv[3]
m = json.load(open(os.path.join(src, 'sweep.json')))
scen = [s['name'] for s in m['scenarios']]
k = 0
for s in scen:
    for a in m['algorithms']:
        for r in range(m['runs']):
            d = os.path.join(out, f'shard-{k % n + 1}')
            rel = os.path.join('jobs', s, f'{a}-{r:03d}.json')
            os.makedirs(os.path.dirname(os.path.join(d, rel)), exist_ok=True)
            shutil.copyfile(os.path.join(src, rel), os.path.join(d, rel))
            k += 1
for i in range(n):
    shutil.copyfile(os.path.join(src, 'sweep.json'), os.path.join(out, f'shard-{i + 1}', 'sweep.json'))
print(k, 'jobs into', n, 'shards')
