#!/usr/bin/env python3
"""What the Python module costs, measured side by side in one process.

    PYTHONPATH=build/release/python /usr/bin/python3 bench/bench_python.py [--repeats 3]

1. swarm3d.run on the coverage demo against the CLI (`swarm3d run --quiet`) on the same
   scenario and seed: median wall time of each (the CLI's includes writing its folder).
2. A Python agent on 100 vehicles: wall time per tick of the rendezvous scenario driven by the
   C++ rendezvous agents and by the same agent ported to Python (examples/python/
   rendezvous_agent.py, which flies the same bits), called every tick and called at round starts
   only (every_tick = False), over the same ticks.
"""

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

import swarm3d

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "examples",
                                "python"))
from rendezvous_agent import Rendezvous  # noqa: E402  (the C++ agent, ported line by line)

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
CLI = os.environ.get("SWARM3D_BIN", os.path.join(ROOT, "build", "release", "scenarios", "swarm3d"))
COVERAGE = os.path.join(ROOT, "scenarios", "coverage_truncated_octahedron.yaml")
RENDEZVOUS = os.path.join(ROOT, "scenarios", "rendezvous.yaml")


def median_wall(fn, repeats):
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        fn()
        times.append(time.perf_counter() - start)
    return statistics.median(times)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--ticks", type=int, default=3000)
    args = parser.parse_args()

    # 1. the coverage demo, module against program
    scenario = swarm3d.load(COVERAGE, seed=1)
    with tempfile.TemporaryDirectory() as out:
        cli = median_wall(lambda: subprocess.run(
            [CLI, "run", COVERAGE, "--seed", "1", "--quiet", "--out", os.path.join(out, "r")],
            check=True, stdout=subprocess.DEVNULL), args.repeats)
    module = median_wall(lambda: swarm3d.run(scenario), args.repeats)
    print(f"coverage demo (TO, 120 vehicles, seed 1), median of {args.repeats}:")
    print(f"  swarm3d run (CLI)  {cli:7.2f} s")
    print(f"  swarm3d.run        {module:7.2f} s   ({100 * (module / cli - 1):+.1f} %)")

    # 2. a Python agent on 100 vehicles
    sets = {"vehicles.count": 100, "stop.max_seconds": 1e6, "stop.max_rounds": 10**9}
    rendezvous = swarm3d.load(RENDEZVOUS, set=sets, seed=1)
    rows = []
    for label, agents in (("C++ rendezvous agents", None),
                          ("Python agent, every tick", lambda i: Rendezvous(every_tick=True)),
                          ("Python agent, round starts", lambda i: Rendezvous(every_tick=False))):
        def go():
            world = swarm3d.World(rendezvous, agents=agents)
            world.tick(args.ticks)
        rows.append((label, median_wall(go, args.repeats) / args.ticks))
    base = rows[0][1]
    print(f"rendezvous, 100 vehicles, {args.ticks} ticks (dt 0.01 s, a round every 0.5 s):")
    for label, per_tick in rows:
        print(f"  {label:28s} {1e3 * per_tick:7.3f} ms/tick  {per_tick / base:5.2f}x  "
              f"(+{1e6 * (per_tick - base) / 100:.2f} us per vehicle per tick)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
