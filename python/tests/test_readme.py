"""The Python examples of the README and of the book (docs/src) run as written, and say what they
print."""
import glob
import os
import re

from conftest import ROOT


def blocks():
    files = [os.path.join(ROOT, "README.md")] + sorted(glob.glob(os.path.join(ROOT, "docs", "src", "*.md")))
    found = []
    for name in files:
        with open(name) as f:
            found += re.findall(r"```python\n(.*?)```", f.read(), re.S)
    return found


def test_the_readme_examples_run(tmp_path, monkeypatch):
    # From a scratch directory holding the repository's assets, as the README's examples run.
    (tmp_path / "assets").symlink_to(os.path.join(ROOT, "assets"))
    monkeypatch.chdir(tmp_path)
    found = blocks()
    assert len(found) >= 3
    for code in found:
        if "Client(\"tcp://" in code:
            continue  # the cluster example needs a cluster's address
        namespace = {}
        exec(compile(code, "README.md", "exec"), namespace)
        if "out" in namespace:
            import polygrasp

            scene = namespace["scene"]
            assert polygrasp.check(scene, critical_mu=True)["critical_mu"] == 0.25
            assert polygrasp.slide(scene, 2)["intervals"] == [[0.0, 1.0]]
            assert namespace["out"]["status"].shape == (1_000_000,)
        if "found" in namespace and "part" in namespace:
            assert (tmp_path / "spanner-best.png").stat().st_size > 10_000
            assert namespace["found"]["upper_bound"] - namespace["found"]["epsilon"] <= 1e-3
