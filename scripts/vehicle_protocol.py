# Issue 12's measurement protocol, shared by scripts/measure_vehicle_plans.py and
# scripts/measure_fa_step.py so the two cannot drift apart: each shipped scenario read with
# planner.profile: recommended and the vehicle limits max_pitch_deg 20, min_turn_radius_m 1000,
# min_depth_m 30 (a scenario's own deeper min depth kept).
import glob, os

HERE = os.path.dirname(os.path.abspath(__file__))


def scenario_files(named):
    """The scenarios named on the command line, or every shipped one."""
    return named or sorted(glob.glob(os.path.join(HERE, '..', 'scenarios', '*.yaml')))


def plannable(d):
    """Whether the protocol runs scenario d (a user's own bathymetry file may not be here)."""
    return d['bathymetry'].get('source') != 'file'


def apply_protocol(d):
    """Scenario mapping d with the recommended profile and the protocol's vehicle limits."""
    d.setdefault('planner', {})['profile'] = 'recommended'
    v = d.setdefault('vehicle', {})
    v['max_pitch_deg'] = 20
    v['min_turn_radius_m'] = 1000
    v['min_depth_m'] = max(30, v.get('min_depth_m', 0))
    return d
