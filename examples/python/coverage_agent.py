#!/usr/bin/env python3
"""A coverage controller written in Python that reaches complete sensing coverage (thesis ch. 2).

Each vehicle runs its own PythonCoverage agent and knows only what it senses and hears:
  1. Common grid by consensus (eqs. cons1, cons2): every round its grid origin q becomes the
     average of its own and its neighbours' last-round values, and it flies to the vertex of
     the grid q defines nearest to it. When its neighbours' origins agree with its own to a
     millimetre for three rounds, it keeps that grid and starts to spread.
  2. Spreading: the first vehicle to arrive at a vertex holds it for good; the others there are
     surplus and move each round to a neighbour vertex (face-adjacent, inside the region) that
     no neighbour reports taken, else to any neighbour vertex, until they find a vacancy.

The script itself is the evaluator: it reads the snapshot after every round (omniscient, never
fed back to the agents) and stops once every vertex of the agreed grid inside the region holds
a vehicle. Run it from the repository (after scripts/demo):

    PYTHONPATH=build/release/python /usr/bin/python3 examples/python/coverage_agent.py
"""

import argparse
import os
import random
import sys

import numpy as np

import swarm3d

HERE = os.path.dirname(os.path.abspath(__file__))
SCENARIO = os.path.join(HERE, "..", "..", "scenarios", "coverage_truncated_octahedron.yaml")
GRID = "truncated_octahedron"


class PythonCoverage(swarm3d.Agent):
    every_tick = False  # a grid algorithm decides once a round; guidance flies between rounds
    guidance = {"arrival_tolerance_m": 0.5}

    def reset(self, context):
        self.context = context
        self.rng = random.Random(context.stream_seed)
        self.q = None              # grid origin (consensus state)
        self.calm_rounds = 0       # rounds in a row the neighbours agreed with q
        self.grid = None           # the Lattice, once agreed
        self.inside = None         # its vertices inside the region
        self.holds = False         # this vehicle holds its vertex for good
        self.target = None

    def step(self, o):
        if self.q is None:
            self.q = np.array(o.position)
        heard = [data for _, data in o.inbox if data is not None]
        if self.grid is None:
            self.consensus(o, heard)
        if self.grid is not None:
            self.spread(o, heard)
        goal = (self.grid or swarm3d.Lattice(GRID, self.context.sensing_range_m, self.q)).position(
            self.target)
        message = {"q": self.q.copy(), "agreed": self.grid is not None,
                   "vertex": self.vertex, "holds": self.holds, "target": self.target}
        return swarm3d.Decision(goal=goal, broadcast=message)

    def consensus(self, o, heard):
        agreed = [m for m in heard if m["agreed"]]
        if agreed:
            # a neighbour already keeps a grid: take it as it is (every agent the same bits)
            self.q = agreed[0]["q"]
        else:
            spread = max((np.abs(m["q"] - self.q).max() for m in heard), default=0.0)
            self.calm_rounds = self.calm_rounds + 1 if spread < 1e-3 else 0
            self.q = (self.q + sum(m["q"] for m in heard)) / (1 + len(heard))  # eq. cons1
        grid = swarm3d.Lattice(GRID, self.context.sensing_range_m, self.q)
        self.vertex = self.target = grid.nearest(o.position)  # eq. cons2
        if agreed or self.calm_rounds >= 3:
            self.grid = grid
            lo, hi = self.context.region
            self.inside = set(grid.vertices_in(lo, hi))

    def spread(self, o, heard):
        me = self.context.id
        self.vertex = self.grid.nearest(o.position)
        holders = {m["vertex"] for m in heard if m["holds"]}
        if self.holds:
            # two holders of one vertex (a message lost, say): the lower id keeps it
            self.holds = all(me < sender for sender, m in o.inbox
                             if m is not None and m["holds"] and m["vertex"] == self.vertex)
        elif self.vertex in self.inside and self.vertex not in holders:
            # first here: rivals that came with it (last round bound here, or already here)
            # yield to the lowest id
            rivals = [sender for sender, m in o.inbox if m is not None and not m["holds"]
                      and self.vertex in (m["vertex"], m["target"])]
            self.holds = all(me < r for r in rivals)
        if self.holds:
            self.target = self.vertex
            return
        taken = holders | {m["target"] for m in heard}
        around = [v for v in self.grid.neighbours(self.vertex) if v in self.inside]
        vacant = [v for v in around if v not in taken]
        self.target = self.rng.choice(vacant or around or [self.vertex])


def occupancy(world, agent):
    """Share of the agreed grid's inside vertices with a vehicle on them (the evaluator)."""
    if agent.grid is None:
        return 0.0
    positions = world.snapshot()["positions"]
    held = {agent.grid.nearest(p) for p in positions
            if np.linalg.norm(agent.grid.position(agent.grid.nearest(p)) - p) < 1.0}
    return len(held & agent.inside) / len(agent.inside)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--quick", action="store_true", help="a smaller region (for tests)")
    parser.add_argument("--out", help="unused; accepted like the other examples")
    parser.add_argument("--max-rounds", type=int, default=1500)
    args = parser.parse_args()

    sets = {"stop.max_rounds": args.max_rounds}
    if args.quick:
        sets.update({"region.size": [40, 40, 40], "vehicles.count": 40})
    scenario = swarm3d.load(SCENARIO, set=sets, seed=args.seed)
    agents = [PythonCoverage() for _ in range(scenario.vehicle_count)]
    world = swarm3d.World(scenario, agents=agents)
    agreed_at = None
    while True:
        stopped = world.round()
        if agreed_at is None and all(a.grid is not None for a in agents):
            agreed_at = world.rounds
        share = occupancy(world, agents[0])
        if share >= 1.0 or stopped:
            break
    snap = world.snapshot()
    spreading = world.rounds - agreed_at if agreed_at is not None else None
    print(f"{scenario.vehicle_count} Python agents on {len(agents[0].inside or [])} "
          f"{GRID} vertices: occupancy {share:.3f} after {world.rounds} rounds "
          f"({agreed_at} to agree on the grid, {spreading} spreading), "
          f"{snap['time_s']:.0f} s simulated, {snap['collisions']} collisions, "
          f"closest surfaces {snap['min_separation_m']:.2f} m")
    return 0 if share >= 1.0 else 1


if __name__ == "__main__":
    sys.exit(main())
