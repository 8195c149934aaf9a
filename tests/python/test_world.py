"""swarm3d.World: stepping a scenario from Python, its snapshots, and agents written in Python."""

import signal
import threading
import unittest

import numpy as np

import swarm3d
from rendezvous_agent import Rendezvous
from support import scenario_path

RENDEZVOUS = scenario_path("rendezvous.yaml")


def small(count=8, **sets):
    overrides = {"vehicles.count": count}
    overrides.update(sets)
    return swarm3d.load(RENDEZVOUS, set=overrides, seed=3)


class GoTo(swarm3d.Agent):
    """Flies to one point; done once there."""

    def __init__(self, goal):
        self.goal = goal

    def step(self, observation):
        return swarm3d.Decision(goal=self.goal)


class PythonRendezvous(swarm3d.Agent):
    """Consensus on a meeting point (thesis eq. cons1) written in Python: each round the
    estimate becomes the average of its own and the neighbours' last-round estimates."""

    every_tick = False

    def reset(self, context):
        self.context = context
        self.estimate = None
        self.heard = []

    def step(self, o):
        if self.estimate is None:
            self.estimate = np.array(o.position)
        heard = [np.asarray(data) for _, data in o.inbox if data is not None]
        self.heard.append(len(heard))
        self.estimate = (self.estimate + sum(heard)) / (1 + len(heard))
        return swarm3d.Decision(goal=self.estimate, broadcast=self.estimate.copy())


class WorldTest(unittest.TestCase):
    def test_stepped_by_hand_equals_run(self):
        scenario = small()
        whole = swarm3d.run(scenario)
        world = swarm3d.World(scenario)
        rounds = 0
        while not world.round():
            rounds += 1
            self.assertTrue(world.round_ended)
        result = world.finish()
        self.assertEqual(result.state_hash, whole.state_hash)
        self.assertEqual(world.state_hash, whole.state_hash)
        self.assertEqual(result.rounds, whole.rounds)
        self.assertGreaterEqual(rounds + 1, whole.rounds)
        np.testing.assert_array_equal(result.metrics["time_s"], whole.metrics["time_s"])
        self.assertIs(world.finish(), result)
        with self.assertRaises(RuntimeError):
            world.tick()

    def test_snapshot_arrays_have_their_shapes_and_are_read_only(self):
        world = swarm3d.World(small(count=5))
        world.tick(20)
        s = world.snapshot()
        self.assertEqual(s["tick"], 20)
        self.assertIs(s.positions, s["positions"])
        with self.assertRaises(AttributeError):
            s.no_such_key
        self.assertEqual(s["positions"].shape, (5, 3))
        self.assertEqual(s["headings"].shape, (5, 3))
        np.testing.assert_allclose(np.linalg.norm(s["headings"], axis=1), 1.0)
        self.assertEqual(s["alive"].dtype, np.bool_)
        self.assertEqual(s["links"].shape[1], 2)
        for key in ("positions", "speeds", "alive", "links", "yaw"):
            with self.assertRaises(ValueError, msg=key):
                s[key][0] = 0
        # a snapshot is a copy: later ticks do not change it
        before = s["positions"].copy()
        world.tick(50)
        np.testing.assert_array_equal(s["positions"], before)
        self.assertFalse(np.array_equal(world.snapshot()["positions"], before))

    def test_iterating_yields_a_snapshot_per_round(self):
        world = swarm3d.World(small(count=4, **{"stop.max_seconds": 5}))
        rounds = [s["round"] for s in world]
        self.assertTrue(world.stopped)
        self.assertEqual(world.stop_reason, "max_seconds")
        self.assertEqual(rounds, sorted(rounds))
        self.assertGreaterEqual(len(rounds), 9)

    def test_ctrl_c_stops_a_long_run_and_the_world_stays_usable(self):
        previous = signal.signal(signal.SIGINT, signal.default_int_handler)
        self.addCleanup(signal.signal, signal.SIGINT, previous)
        world = swarm3d.World(swarm3d.load(scenario_path("coverage_truncated_octahedron.yaml")))
        threading.Timer(0.3, signal.raise_signal, (signal.SIGINT,)).start()
        with self.assertRaises(KeyboardInterrupt):
            world.run()
        self.assertFalse(world.stopped)
        ticks = world.ticks
        self.assertFalse(world.tick())
        self.assertEqual(world.ticks, ticks + 1)

    def test_ctrl_c_stops_swarm3d_run(self):
        previous = signal.signal(signal.SIGINT, signal.default_int_handler)
        self.addCleanup(signal.signal, signal.SIGINT, previous)
        scenario = swarm3d.load(scenario_path("coverage_truncated_octahedron.yaml"))
        threading.Timer(0.3, signal.raise_signal, (signal.SIGINT,)).start()
        with self.assertRaises(KeyboardInterrupt):
            swarm3d.run(scenario)

    def test_a_bad_agents_argument_is_refused(self):
        with self.assertRaises(ValueError):
            swarm3d.World(small(count=3), agents=[None, None])
        with self.assertRaises(TypeError):
            swarm3d.World(small(count=3), agents=[None, object(), None])
        with self.assertRaises(ValueError):
            swarm3d.World(small(count=3), agents={7: GoTo((50, 50, 50))})


class PythonAgentTest(unittest.TestCase):
    def test_python_agents_fly_the_vehicles_without_touching(self):
        scenario = small(count=6, **{"stop.max_seconds": 60})
        centre = (50.0, 50.0, 50.0)
        world = swarm3d.World(scenario, agents=lambda i: GoTo(centre))
        result = world.run()
        s = world.snapshot()
        # every vehicle came to the point, each at its own distance (avoidance kept them apart)
        distances = np.linalg.norm(s["positions"] - np.array(centre), axis=1)
        self.assertLess(distances.max(), 10.0, distances)
        self.assertEqual(result.summary["collisions"], 0)
        gaps = [np.linalg.norm(a - b) for i, a in enumerate(s["positions"])
                for b in s["positions"][i + 1:]]
        self.assertGreater(min(gaps), 2 * 0.3)

    def test_python_consensus_meets_like_the_cpp_one(self):
        scenario = small(count=8, **{"stop.max_seconds": 120})
        agents = [PythonRendezvous() for _ in range(8)]
        world = swarm3d.World(scenario, agents=agents)
        world.run()
        estimates = np.array([a.estimate for a in agents])
        self.assertLess(np.ptp(estimates, axis=0).max(), 1.0, estimates)
        positions = world.snapshot()["positions"]
        self.assertLess(np.linalg.norm(positions - estimates.mean(axis=0), axis=1).max(), 15.0)
        # messages came from neighbours only: everyone heard someone, no one itself
        self.assertTrue(all(max(a.heard) >= 1 for a in agents))
        self.assertTrue(all(max(a.heard) <= 7 for a in agents))

    def test_a_python_port_of_the_cpp_agent_flies_the_same_bits(self):
        # the same controller in Python, through the same guidance and avoidance, gives the C++
        # run's state hash: the binding adds nothing to what an agent sees or does
        # (compared at the tick the C++ run meets: the algorithm judges the C++ agents'
        # estimates only, so it lets the Python run fly on)
        scenario = small(count=8, **{"stop.max_seconds": 40})
        cpp = swarm3d.World(scenario)
        cpp.run()
        self.assertEqual(cpp.stop_reason, "finished")
        for every_tick in (True, False):
            world = swarm3d.World(scenario, agents=lambda i: Rendezvous(every_tick))
            world.tick(cpp.ticks)
            self.assertEqual(world.ticks, cpp.ticks)
            self.assertEqual(world.state_hash, cpp.state_hash, f"every_tick={every_tick}")

    def test_mixed_with_cpp_agents(self):
        scenario = small(count=6, **{"stop.max_seconds": 20})
        hold = {0: GoTo((20.0, 20.0, 20.0))}
        world = swarm3d.World(scenario, agents=hold)
        world.run()
        s = world.snapshot()
        self.assertLess(np.linalg.norm(s["positions"][0] - (20, 20, 20)), 3.0)
        self.assertTrue((s["path_lengths"][1:] > 1.0).all())

    def test_same_seed_same_python_run(self):
        def once():
            world = swarm3d.World(small(count=5, **{"stop.max_seconds": 30}),
                                  agents=[PythonRendezvous() for _ in range(5)])
            return world.run().state_hash
        self.assertEqual(once(), once())

    def test_an_agent_that_raises_stops_the_world(self):
        class Broken(swarm3d.Agent):
            def step(self, observation):
                if observation.tick >= 3:
                    raise KeyError("boom")
                return None

        world = swarm3d.World(small(count=3), agents=[Broken(), None, None])
        with self.assertRaises(KeyError):
            world.tick(10)
        with self.assertRaises(RuntimeError) as caught:
            world.tick()
        self.assertIn("broken", str(caught.exception))

    def test_a_step_that_returns_something_else_is_a_type_error(self):
        class Wrong(swarm3d.Agent):
            def step(self, observation):
                return (1.0, 2.0, 3.0)

        world = swarm3d.World(small(count=2), agents=[Wrong(), None])
        with self.assertRaises(TypeError) as caught:
            world.tick()
        self.assertIn("swarm3d.Decision", str(caught.exception))

    def test_bad_decisions_and_guidance_are_clear_errors(self):
        with self.assertRaises(ValueError) as caught:
            swarm3d.Decision(goal=(1, 2, 3), command=(1, 0, 0))
        self.assertIn("not both", str(caught.exception))
        with self.assertRaises(ValueError) as caught:
            swarm3d.Decision(goal=(1, 2))
        self.assertIn("Decision.goal", str(caught.exception))

        class Tuned(GoTo):
            guidance = {"arrival_tolerance": 0.5}  # the key has a unit suffix

        with self.assertRaises(ValueError) as caught:
            swarm3d.World(small(count=2), agents=[Tuned((1, 1, 1)), None])
        self.assertIn("arrival_tolerance_m", str(caught.exception))

    def test_the_observation_is_local(self):
        seen = []

        class Look(swarm3d.Agent):
            def reset(self, context):
                self.context = context

            def step(self, o):
                seen.append((self.context.id, o.id, o.position.copy(), o.proximity_positions.shape,
                             o.round_start, self.context.stream_seed))
                return swarm3d.Decision(command=(0.0, 0.0, 0.0))

        world = swarm3d.World(small(count=3), agents=[Look(), Look(), Look()])
        world.tick(2)
        start = world.snapshot()["positions"]
        self.assertEqual(len(seen), 6)
        for context_id, own_id, position, proximity_shape, _, _ in seen:
            self.assertEqual(context_id, own_id)
            self.assertEqual(proximity_shape[1], 3)
            np.testing.assert_allclose(position, start[own_id], atol=0.1)
        self.assertTrue(seen[0][4])  # the first tick starts round 0
        self.assertEqual(len({s[5] for s in seen[:3]}), 3)  # each agent its own stream


class LatticeTest(unittest.TestCase):
    def test_vertices_round_trip_and_have_their_neighbours(self):
        g = swarm3d.Lattice("truncated_octahedron", 10.0, origin=(1.0, 2.0, 3.0))
        v = g.nearest((40.0, 41.0, 42.0))
        self.assertEqual(g.nearest(g.position(v)), v)
        self.assertEqual(len(g.neighbours(v)), 14)
        self.assertEqual(len(g.neighbours(v, "nearest")), 8)
        self.assertAlmostEqual(g.volumetric_quotient, 0.6833, places=3)
        inside = g.vertices_in((0, 0, 0), (66, 66, 66))
        covering = g.vertices_in((0, 0, 0), (66, 66, 66), covering=True)
        self.assertGreater(len(covering), len(inside))
        with self.assertRaises(ValueError):
            swarm3d.Lattice("hexagon", 10.0)


if __name__ == "__main__":
    unittest.main()
