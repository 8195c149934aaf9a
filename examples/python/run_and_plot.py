#!/usr/bin/env python3
"""Runs a thesis scenario from Python and plots its metrics with matplotlib.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/run_and_plot.py \
        [scenarios/coverage_hexagonal_prism.yaml] [--seed 3] [--out out/python_plot]

The run is the CLI's, bit for bit (same metrics, summary and state hash for the same seed);
the plot is coverage occupancy (and the share of the region sensed) over rounds for a coverage
scenario, else the scenario's first metric. matplotlib is Debian's python3-matplotlib
(optional: without it the run is printed and the script exits with status 77, "skipped").
"""

import argparse
import os
import sys

import swarm3d

HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT = os.path.join(HERE, "..", "..", "scenarios", "coverage_truncated_octahedron.yaml")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenario", nargs="?", default=DEFAULT)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--out", default="out/python_plot")
    parser.add_argument("--quick", action="store_true",
                        help="a smaller region and swarm (for the tests)")
    args = parser.parse_args()

    sets = {"region.size": [40, 40, 40], "vehicles.count": 40} if args.quick else {}
    result = swarm3d.run(swarm3d.load(args.scenario, set=sets, seed=args.seed))
    s = result.summary
    print(f"{s['scenario']} seed {s['seed']}: success {s['success']}, {s['rounds']} rounds, "
          f"{s['sim_time_s']:.1f} s simulated in {s['wall_time_s']:.2f} s, "
          f"{s['collisions']} collisions, stop: {s['stop_reason']}")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed (apt-get install python3-matplotlib): no plot")
        return 77

    m = result.metrics
    metric = "occupancy_pct" if "occupancy_pct" in m else result.columns[5]
    fig, ax = plt.subplots(figsize=(8, 4.5), dpi=100)
    label = "vertices occupied, %" if metric == "occupancy_pct" else metric
    ax.plot(m["round"], m[metric], color="#1f77b4", lw=2, label=label)
    if "covered_share" in m:
        ax.plot(m["round"], 100 * m["covered_share"], color="#2ca02c", lw=1.5, ls="--",
                label="region within R_s of a vehicle, %")
    if s.get("rounds_to_full", -1) > 0:
        ax.axvline(s["rounds_to_full"], color="grey", lw=1, ls=":")
        ax.annotate(f"full after {s['rounds_to_full']} rounds", (s["rounds_to_full"], 0),
                    xycoords=("data", "axes fraction"), xytext=(-6, 8),
                    textcoords="offset points", ha="right", color="grey")
    ax.set_xlabel("round")
    ax.set_ylabel(label)
    ax.set_title(f"{s['scenario']} (seed {s['seed']})")
    ax.grid(alpha=0.3)
    ax.legend(loc="center right")
    os.makedirs(args.out, exist_ok=True)
    png = os.path.join(args.out, "metrics_python.png")
    fig.savefig(png, bbox_inches="tight")
    print(f"wrote {png}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
