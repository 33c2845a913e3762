# Issue 12's done-when protocol: every shipped scenario with planner.profile: recommended and the
# vehicle limits max_pitch_deg 20, min_turn_radius_m 1000, min_depth_m 30 (a scenario's own deeper
# min depth kept); AMFA, FA, GA and the OMPL planners at AMFA's wall time, 5 runs, one thread.
import json, os, statistics, subprocess, sys, yaml
from vehicle_protocol import apply_protocol, plannable, scenario_files
# usage: python3 scripts/measure_vehicle_plans.py AUVPLAN_BINARY OUT_DIR [SCENARIO...]
binary = sys.argv[1]; out = sys.argv[2]
files = scenario_files(sys.argv[3:])
os.makedirs(out, exist_ok=True)
for f in files:
    d = yaml.safe_load(open(f))
    name = os.path.basename(f)[:-5]
    if not plannable(d): continue
    apply_protocol(d)
    d['planner']['algorithms'] = ['amfa', 'fa', 'ga', 'ompl-informedrrtstar', 'ompl-bitstar', 'ompl-rrtstar']
    d['planner']['runs'] = 5
    d['planner'].setdefault('ompl', {})['match_time_of'] = 'amfa'
    sf = f'{out}/{name}.yaml'; yaml.safe_dump(d, open(sf, 'w'), sort_keys=False)
    od = f'{out}/{name}'
    r = subprocess.run([binary, 'plan', sf, '-o', od, '--threads', '1', '--no-figures'], capture_output=True, text=True)
    if r.returncode > 1:
        print(name, 'ERROR', r.stderr.strip()[-300:]); continue
    res = json.load(open(f'{od}/result.json'))
    per = {}
    for run in res['runs']:
        a = run['algorithm']; p = per.setdefault(a, {'feasible': 0, 'n': 0, 'len': [], 'turn': []})
        p['n'] += 1
        if run['status'] == 'feasible': p['feasible'] += 1
        p['len'].append(run['length_km'])
    line = [name]
    for a, p in per.items():
        line.append(f"{a} {p['feasible']}/{p['n']} med {statistics.median(p['len']):.2f}")
    print(' | '.join(line), flush=True)
    # turning from metrics.csv
    print(open(f'{od}/metrics.csv').read(), flush=True)
