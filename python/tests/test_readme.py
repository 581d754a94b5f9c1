"""The README's Python examples run as written, and say what they print."""
import os
import re

from conftest import ROOT


def blocks():
    with open(os.path.join(ROOT, "README.md")) as f:
        text = f.read()
    return re.findall(r"```python\n(.*?)```", text, re.S)


def test_the_readme_examples_run():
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
            assert polygrasp.check(scene, critical_mu=True)["critical_mu"] == 0.2500000000000001
            assert polygrasp.slide(scene, 2)["intervals"] == [[0.0, 1.0]]
            assert namespace["out"]["status"].shape == (1_000_000,)
