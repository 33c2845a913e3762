# FA's random step under issue 12's protocol: each scenario with planner.profile: recommended and
# the vehicle limits max_pitch_deg 20, min_turn_radius_m 1000, min_depth_m 30 (a scenario's own
# deeper min depth kept), FA alone with the given planner.fa keys, N runs on 2 threads. Prints
# feasible runs and the median length of the feasible ones per scenario, then the total.
# usage: python3 scripts/measure_fa_step.py AUVPLAN OUT_DIR FA_KEYS_JSON RUNS [SCENARIO...]
#   e.g. ... build/src/cli/auvplan /tmp/fa '{"step": "fixed", "alpha": 1}' 10
import json, os, statistics, subprocess, sys, yaml
from vehicle_protocol import apply_protocol, plannable, scenario_files

binary, out, keys, runs = sys.argv[1], sys.argv[2], json.loads(sys.argv[3]), int(sys.argv[4])
files = scenario_files(sys.argv[5:])
os.makedirs(out, exist_ok=True)
feasible_total = runs_total = 0
for f in files:
    d = yaml.safe_load(open(f))
    name = os.path.basename(f)[:-5]
    if not plannable(d):
        continue
    planner = apply_protocol(d)['planner']
    planner['algorithms'] = ['fa']
    planner['runs'] = runs
    planner['fa'] = dict(planner.get('fa', {}), **keys)
    d.get('render', {}).pop('featured', None)  # may name an algorithm not run here
    sf = f'{out}/{name}.yaml'
    yaml.safe_dump(d, open(sf, 'w'), sort_keys=False)
    r = subprocess.run([binary, 'plan', sf, '-o', f'{out}/{name}', '--threads', '2', '--no-figures'],
                       capture_output=True, text=True)
    if r.returncode > 1:
        print(name, 'ERROR', r.stderr.strip()[-300:])
        continue
    res = json.load(open(f'{out}/{name}/result.json'))
    ok = [x['length_km'] for x in res['runs'] if x['status'] == 'feasible']
    feasible_total += len(ok)
    runs_total += len(res['runs'])
    median = f'{statistics.median(ok):.2f}' if ok else '—'
    print(f'{name:26s} {len(ok)}/{len(res["runs"])} median {median} km', flush=True)
print(f'total {feasible_total}/{runs_total}')
