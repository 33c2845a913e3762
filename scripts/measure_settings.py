#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Plans every scenario once per named setting with `auvplan plan --no-figures` and prints, per
(scenario, setting, algorithm), one JSON line: runs, feasible runs, median and best feasible
trajectory length (km), median turning of the trajectory (rad, metrics.csv), median turning of the
route in the planning frame, median run time; OUTDIR/rows.json collects them. Used for the tables
of docs/algorithms.md ("Contracting operator", "Profiles"). Each setting is a set of scenario keys
merged into a copy of the scenario (SETTINGS below); --limits adds the vehicle of issue 12.

usage: scripts/measure_settings.py BIN OUTDIR --scenarios a.yaml,b.yaml --settings NAME,...
       [--runs N] [--limits] [--algorithms amfa,fa,pso,ga] [--threads T] [--extra YAML]
       [--pso-fraction F]
e.g.   scripts/measure_settings.py build/src/cli/auvplan /tmp/sweeps \
         --scenarios $(ls scenarios/*.yaml | paste -sd,) --settings paper,sweeps3,sweeps10 \
         --runs 6 --limits
"""
import argparse, copy, csv, json, math, os, statistics, subprocess, sys, time
import yaml

SETTINGS = {
    "paper": {},
    "sweeps3": {"operators": {"contracting_sweeps": 3}},
    "sweeps10": {"operators": {"contracting_sweeps": 10}},
    "midpoint": {"operators": {"contracting_rule": "midpoint_fraction"}},
    "midpoint3": {"operators": {"contracting_rule": "midpoint_fraction", "contracting_sweeps": 3}},
    "midpoint10": {"operators": {"contracting_rule": "midpoint_fraction", "contracting_sweeps": 10}},
    "alpha10": {"planner": {"amfa": {"alpha_begin": 0.2, "alpha_end": 0.08}}},
    "alpha10_sweeps3": {"planner": {"amfa": {"alpha_begin": 0.2, "alpha_end": 0.08}},
                        "operators": {"contracting_sweeps": 3}},
    "alpha10_sweeps10": {"planner": {"amfa": {"alpha_begin": 0.2, "alpha_end": 0.08}},
                         "operators": {"contracting_sweeps": 10}},
    "alpha10_midpoint": {"planner": {"amfa": {"alpha_begin": 0.2, "alpha_end": 0.08}},
                         "operators": {"contracting_rule": "midpoint_fraction"}},
    "alpha10_midpoint3": {"planner": {"amfa": {"alpha_begin": 0.2, "alpha_end": 0.08}},
                          "operators": {"contracting_rule": "midpoint_fraction",
                                        "contracting_sweeps": 3}},
    "jacobi_sweeps10": {"planner": {"amfa": {"update": "jacobi", "alpha_begin": 0.2,
                                             "alpha_end": 0.08}},
                        "operators": {"contracting_sweeps": 10}},
    "jacobi_sweeps10_alpha": {"planner": {"amfa": {"update": "jacobi"}},
                              "operators": {"contracting_sweeps": 10}},
    "recommended": {"planner": {"profile": "recommended"}},
}
LIMITS = {"vehicle": {"max_pitch_deg": 20, "min_turn_radius_m": 1000, "min_depth_m": 30}}


def merge(dst, src):
    for k, v in src.items():
        if isinstance(v, dict) and isinstance(dst.get(k), dict):
            merge(dst[k], v)
        else:
            dst[k] = copy.deepcopy(v)
    return dst


def turning(points, scale):
    dirs = []
    for a, b in zip(points, points[1:]):
        d = [(b[0] - a[0]) * scale, (b[1] - a[1]) * scale, b[2] - a[2]]
        n = math.sqrt(sum(c * c for c in d))
        if n > 0:
            dirs.append([c / n for c in d])
    total = 0.0
    for u, v in zip(dirs, dirs[1:]):
        cx = u[1] * v[2] - u[2] * v[1]
        cy = u[2] * v[0] - u[0] * v[2]
        cz = u[0] * v[1] - u[1] * v[0]
        total += math.atan2(math.sqrt(cx * cx + cy * cy + cz * cz), sum(p * q for p, q in zip(u, v)))
    return total


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bin")
    ap.add_argument("outdir")
    ap.add_argument("--scenarios", required=True)
    ap.add_argument("--settings", required=True)
    ap.add_argument("--algorithms", default="amfa,fa,pso,ga")
    ap.add_argument("--runs", type=int, default=10)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--limits", action="store_true")
    ap.add_argument("--extra", default="", help="YAML merged into every variant")
    ap.add_argument("--pso-fraction", type=float, default=0.02)
    args = ap.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    rows = []
    for scen in args.scenarios.split(","):
        base = yaml.safe_load(open(scen))
        sname = os.path.splitext(os.path.basename(scen))[0]
        for setting in args.settings.split(","):
            v = copy.deepcopy(base)
            merge(v, {"planner": {"algorithms": args.algorithms.split(","), "runs": args.runs,
                                  "pso": {"max_velocity_fraction": args.pso_fraction}}})
            merge(v, SETTINGS[setting])
            if args.limits:
                merge(v, LIMITS)
            if args.extra:
                merge(v, yaml.safe_load(args.extra))
            # resolve a relative bathymetry path against the original folder
            b = v.get("bathymetry", {})
            if b.get("source") == "file" and not os.path.isabs(b["path"]):
                b["path"] = os.path.join(os.path.dirname(os.path.abspath(scen)), b["path"])
            tag = f"{sname}-{setting}{'-lim' if args.limits else ''}"
            vfile = os.path.join(args.outdir, tag + ".yaml")
            with open(vfile, "w") as f:
                yaml.safe_dump(v, f, sort_keys=False)
            out = os.path.join(args.outdir, tag)
            t0 = time.time()
            p = subprocess.run([args.bin, "plan", vfile, "-o", out, "--no-figures", "--threads",
                                str(args.threads)], capture_output=True, text=True)
            wall = time.time() - t0
            if p.returncode == 2:
                print(p.stderr, file=sys.stderr)
                sys.exit(2)
            res = json.load(open(os.path.join(out, "result.json")))
            comp = res["frame"]["horizontal_compression"] if "frame" in res else 1.0
            by = {}
            with open(os.path.join(out, "metrics.csv")) as f:
                for r in csv.DictReader(f):
                    by.setdefault(r["algorithm"], []).append(r)
            for alg, rs in by.items():
                feas = sum(r["status"] == "feasible" for r in rs)
                lengths = [float(r["length_km"]) for r in rs]
                turns = [float(r["turning_rad"]) for r in rs]
                secs = [float(r["seconds"]) for r in rs]
                # route turning in the planning frame from the run's path.csv
                rturn = []
                for r in rs:
                    pc = os.path.join(out, "runs", f"{alg}-{int(r['run']):03d}", "path.csv")
                    if os.path.exists(pc):
                        pts = [(float(x["x"]), float(x["y"]), float(x["z"]))
                               for x in csv.DictReader(open(pc))]
                        rturn.append(turning(pts, 1.0))
                row = dict(scenario=sname, setting=setting, algorithm=alg, runs=len(rs),
                           feasible=feas, median_km=statistics.median(lengths),
                           best_km=min((l for l, r in zip(lengths, rs) if r["status"] == "feasible"),
                                       default=float("nan")),
                           median_turn=statistics.median(turns),
                           median_route_turn=statistics.median(rturn) if rturn else float("nan"),
                           median_s=statistics.median(secs), wall=wall)
                rows.append(row)
                print(json.dumps(row), flush=True)
    with open(os.path.join(args.outdir, "rows.json"), "w") as f:
        json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
