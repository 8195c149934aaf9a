"""swarm3d.run and swarm3d.batch: the CLI's numbers, bit for bit, and reproducible."""

import os
import threading
import time
import unittest

import numpy as np

import swarm3d
from support import fresh_dir, read_metrics_csv, read_summary, run_cli, scenario_path

RENDEZVOUS = scenario_path("rendezvous.yaml")


class RunTest(unittest.TestCase):
    def test_summary_and_metrics_equal_the_clis(self):
        out = fresh_dir(self, "cli")
        cli = run_cli("run", RENDEZVOUS, "--seed", "5", "--quiet", "--out", out)
        self.assertEqual(cli.returncode, 0, cli.stderr)
        result = swarm3d.run(swarm3d.load(RENDEZVOUS, seed=5))
        summary = read_summary(out)
        self.assertEqual(list(summary), list(result.summary))
        for key, value in summary.items():
            if key != "wall_time_s":
                self.assertEqual(result.summary[key], value, key)
        metrics = read_metrics_csv(out)
        self.assertEqual(list(metrics), result.columns)
        for column, values in metrics.items():
            np.testing.assert_array_equal(result.metrics[column], np.array(values), column)
        self.assertEqual(result.stop_reason, summary["stop_reason"])
        self.assertIsNone(result.out)

    def test_out_writes_the_folder_the_cli_writes(self):
        cli_out, py_out = fresh_dir(self, "cli"), fresh_dir(self, "py")
        self.assertEqual(run_cli("run", RENDEZVOUS, "--seed", "2", "--quiet", "--out",
                                 cli_out).returncode, 0)
        result = swarm3d.run(swarm3d.load(RENDEZVOUS, seed=2), out=py_out)
        self.assertEqual(result.out, py_out)
        with open(os.path.join(cli_out, "metrics.csv"), "rb") as a, \
                open(os.path.join(py_out, "metrics.csv"), "rb") as b:
            self.assertEqual(a.read(), b.read())
        self.assertEqual(read_summary(py_out)["rounds"], read_summary(cli_out)["rounds"])

    def test_frames_go_into_the_folder_and_change_no_result(self):
        out = fresh_dir(self, "frames")
        scenario = swarm3d.load(RENDEZVOUS, seed=4, set={
            "vehicles.count": 5, "render.size": [160, 90], "render.every_rounds": 10})
        with_frames = swarm3d.run(scenario, out=out, frames=True)
        self.assertGreater(with_frames.frames_written, 1)
        frames = sorted(os.listdir(os.path.join(out, "frames")))
        self.assertEqual(len(frames), with_frames.frames_written)
        self.assertTrue(frames[0].endswith(".png"))
        without = swarm3d.run(scenario)
        self.assertEqual(without.frames_written, 0)
        self.assertEqual(with_frames.state_hash, without.state_hash)

    def test_an_unwritable_folder_is_refused_before_the_run(self):
        parent = fresh_dir(self, "ro")
        blocker = os.path.join(parent, "file")
        with open(blocker, "w", encoding="utf-8") as f:
            f.write("not a folder")
        with self.assertRaises(RuntimeError) as caught:
            swarm3d.run(swarm3d.load(RENDEZVOUS), out=os.path.join(blocker, "run"))
        self.assertIn("file", str(caught.exception))

    def test_same_seed_same_result_other_seed_other_result(self):
        a = swarm3d.run(swarm3d.load(RENDEZVOUS, seed=9))
        b = swarm3d.run(swarm3d.load(RENDEZVOUS, seed=9))
        c = swarm3d.run(swarm3d.load(RENDEZVOUS, seed=10))
        self.assertEqual(a.state_hash, b.state_hash)
        for column in a.columns:
            np.testing.assert_array_equal(a.metrics[column], b.metrics[column])
        self.assertNotEqual(a.state_hash, c.state_hash)

    def test_metrics_cannot_be_written_through(self):
        result = swarm3d.run(swarm3d.load(RENDEZVOUS))
        with self.assertRaises(ValueError):
            result.metrics["time_s"][0] = 1.0

    def test_the_gil_is_released_while_cpp_runs(self):
        def spin_rate(thread):
            """Loops per second this thread makes while `thread` runs."""
            spins = 0
            start = time.perf_counter()
            thread.start()
            while thread.is_alive():
                spins += 1
            elapsed = time.perf_counter() - start
            thread.join()
            return spins / elapsed, elapsed

        # the rate beside a thread that holds no GIL (it sleeps), then beside a run
        idle, _ = spin_rate(threading.Thread(target=time.sleep, args=(0.2,)))
        # vehicles that never hear each other: the run lasts its whole minute of simulated time
        scenario = swarm3d.load(RENDEZVOUS, set={"vehicles.count": 10, "comms.range": 1,
                                                 "stop.max_seconds": 60, "stop.no_progress_s": 0})
        done = []
        worker = threading.Thread(target=lambda: done.append(swarm3d.run(scenario)))
        running, elapsed = spin_rate(worker)
        self.assertTrue(done)
        self.assertGreater(elapsed, 0.05)
        # held for the run, the GIL would let this thread loop only between Python's 5 ms switch
        # intervals at its ends: a few per cent of the idle rate
        self.assertGreater(running, 0.25 * idle,
                           f"{running:.0f}/s beside the run, {idle:.0f}/s idle")

    def test_any_thread_count_gives_the_same_run(self):
        # enough vehicles that the decisions are split among the threads
        scenario = swarm3d.load(RENDEZVOUS, seed=6, set={"vehicles.count": 80,
                                                         "stop.max_seconds": 10})
        one = swarm3d.run(scenario, threads=1)
        for threads in (2, 3):
            other = swarm3d.run(scenario, threads=threads)
            self.assertEqual(other.state_hash, one.state_hash, threads)
            np.testing.assert_array_equal(other.metrics["max_to_centroid_m"],
                                          one.metrics["max_to_centroid_m"])
        with self.assertRaises(ValueError) as caught:
            swarm3d.run(scenario, threads=0)
        self.assertIn("threads", str(caught.exception))


class BatchTest(unittest.TestCase):
    def test_trials_as_arrays_whatever_the_jobs(self):
        scenario = swarm3d.load(RENDEZVOUS, set={"vehicles.count": 6})
        one = swarm3d.batch(scenario, trials=4, jobs=1)
        two = swarm3d.batch(scenario, trials=4, jobs=2)
        self.assertEqual(len(one.trials["rounds"]), 4)
        np.testing.assert_array_equal(one.trials["trial"], [0, 1, 2, 3])
        for key in ("rounds", "sim_time_s", "min_separation_m", "success"):
            np.testing.assert_array_equal(one.trials[key], two.trials[key], key)
        self.assertTrue(one.trials["ok"].all())
        self.assertEqual(one.trials["success"].dtype, np.bool_)
        self.assertEqual(one.stats[0]["trials"], 4)
        self.assertIn("rounds", one.stats[0]["metrics"])
        # trial t is the run of world.trial = t
        single = swarm3d.run(swarm3d.load(RENDEZVOUS, set={"vehicles.count": 6}, trial=2))
        self.assertEqual(one.trials["rounds"][2], single.rounds)

    def test_vary_makes_variants(self):
        scenario = swarm3d.load(RENDEZVOUS, set={"vehicles.count": 5})
        b = swarm3d.batch(scenario, trials=2, jobs=2, vary={"comms.range": [30, 200]})
        self.assertEqual(b.variants, ["comms.range=30", "comms.range=200"])
        np.testing.assert_array_equal(b.trials["variant"], [0, 0, 1, 1])
        self.assertIn("comms.range=30", b.table)

    def test_bad_vary_is_a_usage_error(self):
        scenario = swarm3d.load(RENDEZVOUS)
        with self.assertRaises(ValueError):
            swarm3d.batch(scenario, trials=1, vary={"comms.range": [30, 30, ""]})
        with self.assertRaises(ValueError):
            swarm3d.batch(scenario, trials=0)


if __name__ == "__main__":
    unittest.main()
