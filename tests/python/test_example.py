"""examples/optimise_hold_down.py runs end to end on the coarse installation with a tiny budget
(the full search on the reference is run by hand: docs/python.md)."""
import importlib.util
import pathlib

import simchair
from conftest import SOURCE_DIR


def test_the_example_runs_and_its_optimum_is_feasible(coarse_file, tmp_path, capsys):
    spec = importlib.util.spec_from_file_location("optimise_hold_down",
                                                  SOURCE_DIR / "examples" / "optimise_hold_down.py")
    example = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(example)
    status = example.main(["--installation", str(coarse_file), "--work", str(tmp_path), "--evaluations", "4"])
    out = capsys.readouterr().out
    assert status == 0, out  # the design it reports is feasible
    assert "passages" in out and (tmp_path / "optimise_hold_down.png").stat().st_size > 10000
    optimum = simchair.Installation.load(tmp_path / "optimum.toml")
    assert optimum.get("hold_down_ring.lead_in_angle_deg") >= 0.0
    assert pathlib.Path(optimum.get("liner.pulltest")).is_absolute()
