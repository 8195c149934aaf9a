"""What the swarm3d Python tests share: the source tree, the CLI binary, fresh folders."""

import json
import os
import shutil
import subprocess
import tempfile

SOURCE_DIR = os.environ.get("SWARM3D_SOURCE_DIR", "")
SWARM3D_BIN = os.environ.get("SWARM3D_BIN", "")


def scenario_path(name):
    """A shipped scenario file."""
    if not SOURCE_DIR:
        raise RuntimeError("SWARM3D_SOURCE_DIR is not set (run via ctest)")
    return os.path.join(SOURCE_DIR, "scenarios", name)


def fresh_dir(test, prefix):
    """A new empty folder, removed when the test ends."""
    path = tempfile.mkdtemp(prefix=f"swarm3d_py_{prefix}_")
    test.addCleanup(shutil.rmtree, path, True)
    return path


def run_cli(*args):
    """Runs the swarm3d program; returns the finished process (stdout and stderr as text)."""
    if not SWARM3D_BIN:
        raise RuntimeError("SWARM3D_BIN is not set (run via ctest)")
    env = dict(os.environ)
    env.pop("LD_PRELOAD", None)  # the program links its sanitizers itself
    return subprocess.run([SWARM3D_BIN, *args], capture_output=True, text=True, env=env,
                          check=False)


def read_summary(folder):
    with open(os.path.join(folder, "summary.json"), encoding="utf-8") as f:
        return json.load(f)


def read_metrics_csv(folder):
    """metrics.csv as {column: [float]}, in column order."""
    with open(os.path.join(folder, "metrics.csv"), encoding="utf-8") as f:
        lines = f.read().splitlines()
    columns = lines[0].split(",")
    values = {c: [] for c in columns}
    for line in lines[1:]:
        for c, text in zip(columns, line.split(",")):
            values[c].append(float(text))
    return values
