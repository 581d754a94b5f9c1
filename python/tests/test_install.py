"""The package under test is the one users install: the wheel built by `maturin build`, installed
with pip into the environment's site-packages (not the source tree, not `maturin develop`), at the
workspace's version; the sdist beside it carries the sources a build from it needs."""
import glob
import os
import sysconfig
import tarfile

import pytest

import polygrasp
from conftest import ROOT


def workspace_version():
    with open(os.path.join(ROOT, "Cargo.toml")) as f:
        text = f.read()
    section = text[text.index("[workspace.package]"):]
    line = next(l for l in section.splitlines() if l.startswith("version"))
    return line.split("=", 1)[1].strip().strip('"')


def test_the_installed_package_is_the_wheel():
    site = os.path.realpath(sysconfig.get_paths()["purelib"])
    here = os.path.realpath(os.path.dirname(polygrasp.__file__))
    assert here.startswith(site), f"polygrasp imported from {here}, not from {site}"
    assert polygrasp.__version__ == workspace_version()


@pytest.mark.skipif("POLYGRASP_WHEELS" not in os.environ, reason="the test script builds the wheels")
def test_the_wheel_is_abi3_and_the_sdist_has_the_sources():
    out = os.environ["POLYGRASP_WHEELS"]
    version = workspace_version()
    wheels = glob.glob(os.path.join(out, f"polygrasp-{version}-*.whl"))
    assert len(wheels) == 1 and "-cp39-abi3-" in wheels[0], wheels
    sdists = glob.glob(os.path.join(out, f"polygrasp-{version}.tar.gz"))
    assert len(sdists) == 1, os.listdir(out)
    with tarfile.open(sdists[0]) as tar:
        names = tar.getnames()
    for needed in ["pyproject.toml", "python/src/lib.rs", "polygrasp/__init__.py",
                   "crates/closure/src/lib.rs", "src/lib.rs"]:
        assert any(n.endswith(needed) for n in names), (needed, names[:20])
