#!/usr/bin/env python3
"""The C++ rendezvous agent (controllers/rendezvous.cpp) ported to Python line by line: the same
arithmetic in the same order, so it flies the vehicles bit for bit as the C++ agent does.

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/rendezvous_agent.py

runs scenarios/rendezvous.yaml with the C++ agents and with this one and compares the worlds
at the tick the C++ vehicles meet (the scenario's algorithm judges only its own agents, so it
does not stop the Python run). tests/python and bench/bench_python.py use the class.
"""

import argparse
import os
import sys

import swarm3d

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIO = os.path.join(HERE, "..", "..", "scenarios", "rendezvous.yaml")


class Rendezvous(swarm3d.Agent):
    """Consensus on a meeting point (thesis eq. cons1); every vehicle holds its own station."""

    guidance = {"arrival_tolerance_m": 0.5}  # the algorithm's arrival_tolerance_m default

    def __init__(self, every_tick=True):
        self.every_tick = every_tick

    def reset(self, context):
        self.context = context
        self.estimate = None
        self.goal = None
        self.station = -1

    def step(self, o):
        if self.estimate is None:
            self.estimate = self.goal = tuple(o.position)
        if not o.round_start:
            return swarm3d.Decision(goal=self.goal)
        heard = [(sender, data) for sender, data in o.inbox if data is not None]
        # ConsensusAverage: own value plus the neighbours' in inbox order, over 1 + n
        sx, sy, sz = self.estimate
        for _, (estimate, _) in heard:
            sx += estimate[0]
            sy += estimate[1]
            sz += estimate[2]
        n = 1 + len(heard)
        self.estimate = (sx / n, sy / n, sz / n)
        self.station = swarm3d.assign_station(self.context.id, self.station,
                                              [(sender, station) for sender, (_, station) in heard])
        clearance = 2.0 * self.context.profile["radius_m"]
        lo, hi = self.context.region
        lo = tuple(x + clearance for x in lo)
        hi = tuple(x - clearance for x in hi)
        base = tuple(min(max(e, a), b) for e, a, b in zip(self.estimate, lo, hi))
        self.goal = tuple(swarm3d.station_point(base, self.station, self.context.station_spacing_m,
                                                self.context.profile["v_min_m_s"] <= 0.0, lo, hi))
        return swarm3d.Decision(goal=self.goal, broadcast=(self.estimate, self.station))


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[1])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--quick", action="store_true", help="8 vehicles, seed 3 (for the tests)")
    parser.add_argument("--out", help="unused; accepted like the other examples")
    args = parser.parse_args()
    scenario = swarm3d.load(SCENARIO, seed=3 if args.quick else args.seed,
                            set={"vehicles.count": 8} if args.quick else None)
    cpp = swarm3d.World(scenario)
    result = cpp.run()
    python = swarm3d.World(scenario, agents=lambda i: Rendezvous(every_tick=False))
    python.tick(cpp.ticks)
    same = python.state_hash == cpp.state_hash
    print(f"{scenario.vehicle_count} C++ agents: {result.stop_reason} "
          f"(met {result.summary['met']}) after {result.sim_time_s:.2f} s "
          f"({cpp.ticks} ticks); the Python agents' world at that tick is "
          f"{'bit-identical to' if same else 'DIFFERENT from'} the C++ agents' "
          f"(state hash {python.state_hash:016x})")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main())
