#!/usr/bin/env python3
"""Tunes a formation gain with scipy.optimize: the fictitious-target distance c_0 (thesis eq. 12,
c_0 > 2 V_max / u_max) that makes four fixed-wing robots form a regular tetrahedron soonest.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/tune_formation.py

Each evaluation is a batch of seeded trials (the same seeds for every c_0, so the comparison
is paired); a trial that never converges counts as the run's time limit. SciPy is Debian's
python3-scipy (optional: without it the script exits with status 77, "skipped").
"""

import argparse
import math
import os
import sys

import numpy as np

import swarm3d

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIO = os.path.join(HERE, "..", "..", "scenarios", "formation_tetrahedron_4.yaml")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--trials", type=int, default=4)
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--quick", action="store_true", help="fewer trials and evaluations")
    parser.add_argument("--out", help="unused; accepted like the other examples")
    args = parser.parse_args()
    try:
        from scipy.optimize import minimize_scalar
    except ImportError:
        print("SciPy is not installed (apt-get install python3-scipy): nothing to tune with")
        return 77

    trials = 2 if args.quick else args.trials
    limit_s = 60.0 if args.quick else 120.0
    # the fixed wing's V_max / u_max: c_0 must exceed 2·8/2 = 8 m
    low, high = 8.5, 40.0
    evaluations = []

    def mean_time(c0):
        scenario = swarm3d.load(SCENARIO, set={"algorithm.c0": float(c0),
                                               "stop.max_seconds": limit_s})
        b = swarm3d.batch(scenario, trials=trials, jobs=args.jobs)
        t = np.where(b.trials["time_to_converge_s"] < 0, limit_s, b.trials["time_to_converge_s"])
        evaluations.append((c0, float(t.mean())))
        print(f"  c0 = {c0:6.2f} m: mean time to converge {t.mean():6.1f} s over {trials} trials")
        return float(t.mean())

    print(f"tuning c0 in [{low}, {high}] m on {trials} seeded trials per evaluation")
    best = minimize_scalar(mean_time, bounds=(low, high), method="bounded",
                           options={"maxiter": 4 if args.quick else 12, "xatol": 0.5})
    default = mean_time(10.0)
    # the best point evaluated (the optimizer's own, or the scenario's default if that was better)
    c0, seconds = min(evaluations, key=lambda e: e[1])
    print(f"best c0 = {c0:.2f} m: {seconds:.1f} s (optimizer's last {best.x:.2f} m; the scenario's "
          f"c0 = 10 m: {default:.1f} s; {len(evaluations)} evaluations)")
    return 0 if math.isfinite(seconds) else 1


if __name__ == "__main__":
    sys.exit(main())
