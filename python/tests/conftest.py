"""Shared helpers: the repository's paths, and the command line, whose JSON the package must
reproduce."""
import json
import os
import subprocess

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
GRASPS = os.path.join(ROOT, "assets", "grasps")
OBJECTS = os.path.join(ROOT, "assets", "objects")
DATA = os.path.join(ROOT, "tests", "data")


def cli_binary():
    """The polygrasp binary: $POLYGRASP_BIN (the test script builds it), else a cargo build."""
    path = os.environ.get("POLYGRASP_BIN")
    if path:
        return path
    subprocess.run(["cargo", "build", "--release", "-q", "--bin", "polygrasp"], cwd=ROOT, check=True)
    return os.path.join(ROOT, "target", "release", "polygrasp")


@pytest.fixture(scope="session")
def cli():
    """Runs the command line: (exit code, parsed stdout JSON or text, stderr)."""
    binary = cli_binary()

    def run(*args, json_out=True, stdin=None):
        p = subprocess.run([binary, *args], capture_output=True, text=True, input=stdin)
        out = p.stdout
        if json_out and p.returncode in (0, 1, 3) and out.strip():
            out = json.loads(out)
        return p.returncode, out, p.stderr.strip()

    return run


def load(path):
    with open(path) as f:
        return json.load(f)


def grasp_files():
    return sorted(os.path.join(GRASPS, f) for f in os.listdir(GRASPS) if f.endswith(".json"))


def object_files():
    return sorted(os.path.join(OBJECTS, f) for f in os.listdir(OBJECTS) if f.endswith(".json"))


def reference_scenes(limit_per_file=40):
    """Three-contact scenes of the reference cases in tests/data, as scene dicts."""
    scenes = []
    for name in ["pentagon.json", "trapezoid.json", "u_shape.json", "wedge_20deg.json", "convex_7gon.json"]:
        d = load(os.path.join(DATA, name))
        for g in d["grasps"][:limit_per_file]:
            contacts = []
            for c in g["contacts"]:
                if c["model"] == "frictional":
                    contacts.append({"edge": c["edge"], "s": c["s"], "mu": c["mu"]})
                else:
                    contacts.append({"edge": c["edge"], "s": c["s"], "model": "frictionless"})
            scenes.append({"vertices": d["polygon"], "contacts": contacts})
    return scenes
