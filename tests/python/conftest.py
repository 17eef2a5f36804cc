"""Shared fixtures of the Python tests (ctest label `python`; tests/CMakeLists.txt
runs each file with PYTHONPATH=build/python, SIMCHAIR_SOURCE_DIR and SIMCHAIR_BINARY)."""
import os
import pathlib

import pytest

import simchair

SOURCE_DIR = pathlib.Path(os.environ.get("SIMCHAIR_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BINARY = os.environ.get("SIMCHAIR_BINARY", str(SOURCE_DIR / "build" / "simchair"))
REFERENCE = SOURCE_DIR / "data" / "reference" / "saloberkopf-like.toml"
# The reference's spring tables as the pipeline makes them (tests/dynamics/reference_tables/SOURCE.md).
REFERENCE_TABLES = SOURCE_DIR / "tests" / "dynamics" / "reference_tables"


def reference_text():
    """The reference installation's text with absolute pull-test paths (readable from any folder)."""
    d = str(REFERENCE.parent) + "/"
    text = REFERENCE.read_text()
    for f in ("pulltest/liner-pulltest.csv", "pulltest/pulltest-geometry.toml"):
        text = text.replace('"%s"' % f, '"%s%s"' % (d, f), 1)
    return text


def replace_once(text, old, new):
    assert text.count(old) >= 1, old
    return text.replace(old, new, 1)


def coarse_text():
    """The reference with the coarse numerics of tests/pipeline/coarse_installation.h:
    frictionless coarse rubber models, 7 ring load points, speeds 2.2 and 2.6 m/s;
    the chain runs in seconds (these tests check the front end, not the solvers)."""
    text = reference_text()
    text = replace_once(text, "speeds = [1.4, 1.8, 2.2, 2.6, 2.8]", "speeds = [2.2, 2.6]")
    text = replace_once(text, "load_points = 31", "load_points = 7")
    text = replace_once(text, "friction = 0.5                # rubber on steel                   (assumed)",
                        "friction = 0.0")
    text = replace_once(text, "friction = 0.5                # (assumed)", "friction = 0.0")
    start = text.index("[hold_down_ring.model]\n")
    text = text[:start] + text[text.index("\n[", start) + 1:]
    text = replace_once(text, 'rubber = "hold_down_rubber"',
                        'rubber = "hold_down_rubber"\nmodel = { element_size = 0.0125, contact_element_size = 0.005, '
                        'depth_increments = 5 }')
    text = replace_once(text, "thickness = 0.020             # m, rubber sleeve around the ring tube (assumed)",
                        "thickness = 0.020\nmodel = { element_size = 0.01, contact_element_size = 0.004, "
                        "depth_increments = 5 }")
    return text


@pytest.fixture
def reference():
    return simchair.Installation.load(REFERENCE)


@pytest.fixture(scope="session")
def coarse_file(tmp_path_factory):
    f = tmp_path_factory.mktemp("coarse") / "installation.toml"
    f.write_text(coarse_text())
    return f


@pytest.fixture(scope="session")
def coarse_tables(coarse_file, tmp_path_factory):
    """ring, rubber, fit-liner and combine of the coarse installation, once per session."""
    out = tmp_path_factory.mktemp("coarse_tables")
    inst = simchair.Installation.load(coarse_file)
    return out, simchair.prepare_tables(inst, out)
