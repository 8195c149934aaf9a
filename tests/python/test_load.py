"""swarm3d.load: scenarios, overrides, and the CLI's one-line errors as exceptions."""

import os
import unittest
import warnings

import swarm3d
from support import fresh_dir, scenario_path


class LoadTest(unittest.TestCase):
    def test_loads_a_shipped_scenario(self):
        s = swarm3d.load(scenario_path("rendezvous.yaml"))
        self.assertEqual(s.algorithm, "rendezvous")
        self.assertGreater(s.vehicle_count, 1)
        lo, hi = s.region
        self.assertTrue((hi > lo).all())
        self.assertIn("rendezvous", repr(s))

    def test_overrides_and_seed_apply_before_validation(self):
        s = swarm3d.load(scenario_path("rendezvous.yaml"),
                         set={"comms.range": 30, "vehicles.count": 7}, seed=12, trial=3)
        self.assertEqual(s.comm_range_m, 30.0)
        self.assertEqual(s.vehicle_count, 7)
        self.assertEqual(s.seed, 12)
        self.assertEqual(s.trial, 3)
        self.assertIn("comms.range=30", s.sets)

    def test_values_become_yaml(self):
        s = swarm3d.load(scenario_path("rendezvous.yaml"), set={
            "vehicles.count": 2,
            "vehicles.placement": {"positions": [[10, 50, 50], [90, 50.5, 50]]},
            "vehicles.physical_collisions": True})
        self.assertEqual(s.vehicle_count, 2)

    def test_a_bad_value_raises_the_clis_line(self):
        with self.assertRaises(swarm3d.LoadError) as caught:
            swarm3d.load(scenario_path("rendezvous.yaml"), set={"comms.range": -3})
        message = str(caught.exception)
        self.assertIn("rendezvous.yaml", message)
        self.assertIn("comms.range", message)
        self.assertNotIn("\n", message)
        self.assertIsInstance(caught.exception, ValueError)

    def test_a_malformed_file_names_its_line(self):
        path = os.path.join(fresh_dir(self, "load"), "bad.yaml")
        with open(path, "w", encoding="utf-8") as f:
            f.write("name: bad\nalgorithm:\n  name: rendezvous\nvehicles:\n  count: [1, 2\n")
        with self.assertRaises(swarm3d.LoadError) as caught:
            swarm3d.load(path)
        self.assertTrue(str(caught.exception).startswith(path + ":"), str(caught.exception))

    def test_a_missing_file_is_a_load_error(self):
        with self.assertRaises(swarm3d.LoadError) as caught:
            swarm3d.load("/nonexistent/scenario.yaml")
        self.assertIn("/nonexistent/scenario.yaml", str(caught.exception))

    def test_doubtful_scenarios_warn(self):
        with warnings.catch_warnings(record=True) as seen:
            warnings.simplefilter("always")
            # a meeting radius larger than the placement: met before anything moves
            swarm3d.load(scenario_path("rendezvous.yaml"),
                         set={"algorithm.meet_radius_m": 1000})
        self.assertTrue(any(issubclass(w.category, swarm3d.ScenarioWarning) for w in seen))

    def test_a_value_python_cannot_write_is_a_type_error(self):
        with self.assertRaises(TypeError):
            swarm3d.load(scenario_path("rendezvous.yaml"), set={"comms.range": object()})


if __name__ == "__main__":
    unittest.main()
