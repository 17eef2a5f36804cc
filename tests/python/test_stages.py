"""ring, rubber, fit_liner, combine, run, sweep and compare from Python, on the reference
(the quick stages) and on its coarse variant (conftest.coarse_text: the chain in seconds);
each checked against the command's own files or its definition."""
import pathlib
import shutil
import subprocess

import numpy as np
import pytest

import simchair
from conftest import BINARY


def test_ring_is_the_commands_table(reference, tmp_path):
    k1 = simchair.ring(reference, tmp_path / "py")["guide_ring_k1"]
    subprocess.run([BINARY, "ring", str(reference.source), "--out", str(tmp_path / "cli")], check=True,
                   capture_output=True)
    cli = simchair.read_table(tmp_path / "cli" / "guide_ring_k1.csv")
    assert k1.columns == cli.columns and k1.meta["input_hash"] == cli.meta["input_hash"]
    assert np.array_equal(k1.array(), cli.array())
    assert k1.units["theta_deg"] == "deg" and k1.units["k_rr_N_per_m"] == "N/m"
    assert np.all(k1["k_rr_N_per_m"] > 0) and k1["theta_deg"][0] == 0.0 and k1["theta_deg"][-1] == 15.0


def test_fit_liner_on_the_reference(reference, tmp_path):
    m = simchair.fit_liner(reference)["liner_moment"]
    assert m.columns == ["phi_rad", "M_Nm", "M_lo_Nm", "M_hi_Nm"]
    phi, M = m["phi_rad"], m["M_Nm"]
    assert np.all(M[phi > 0.02] < 0) and np.all(M[phi < -0.02] > 0)  # a righting moment
    assert np.all(m["M_lo_Nm"] <= M) and np.all(M <= m["M_hi_Nm"])
    subprocess.run([BINARY, "fit-liner", str(reference.source), "--out", str(tmp_path)], check=True,
                   capture_output=True)
    cli = simchair.read_table(tmp_path / "liner_moment.csv")
    assert m.meta["input_hash"] == cli.meta["input_hash"] and np.array_equal(m.array(), cli.array())


def test_far_tension_is_the_fits_refusal(reference):
    far = reference.copy().set("rope.tension", 400.0e3)  # set accepts it: the fit takes the allowance
    with pytest.raises(simchair.InputError, match="tension"):
        simchair.fit_liner(far)
    assert len(simchair.fit_liner(far, allow_tension_extrapolation=True)["liner_moment"]) > 10


def test_rubber_and_combine_on_the_coarse_installation(coarse_tables):
    out, tables = coarse_tables
    insert, cushion = tables["hold_down_insert"], tables["guide_ring_cushion"]
    assert insert["depth_m"][0] == 0.0 and np.all(np.diff(insert["force_N"]) > 0)
    assert set(np.unique(cushion["offset_m"])) and len(cushion) > 5
    hold_down, effective = tables["hold_down_ring"], tables["guide_ring_effective"]
    assert hold_down.meta["input_hash"] == effective.meta["input_hash"]
    # the steel ring in series with the cushion is softer than the cushion alone
    depth = effective["depth_m"]
    rubber_depth = effective["rubber_depth_m"]
    assert np.all(rubber_depth <= depth + 1e-15)
    assert (out / "guide_ring_effective_offsets.csv").exists()


def test_pandas_where_installed(reference):
    pandas = pytest.importorskip("pandas")
    k1 = simchair.ring(reference)["guide_ring_k1"]
    frame = k1.to_pandas()
    assert isinstance(frame, pandas.DataFrame) and list(frame.columns) == k1.columns


def test_run_compare_and_sweep(coarse_file, coarse_tables, tmp_path):
    inst = simchair.Installation.load(coarse_file)
    # the rubber curves as asked for (a run extends them where passages go deeper: other tables)
    a = simchair.run(inst, tmp_path / "a", load_cases=[6], report=False, extend_rubber_curves=False)
    rows = a.summary
    assert len(rows) == 2 and list(rows["speed_m_per_s"]) == [2.2, 2.6] and a.within_curves
    # the same passage from simulate on the run's tables
    p = simchair.simulate(inst, 6, 2.6, tables=a.out)
    assert p.peak("C_abs_N") == pytest.approx(rows["C_abs_N"][1], rel=1e-6)
    b_inst = inst.copy().set("hold_down_ring.lead_in_angle_deg", 8.0)
    shutil.copytree(a.out, tmp_path / "b")  # a run reuses what its folder has for the same inputs
    b = simchair.run(b_inst, tmp_path / "b", load_cases=[6], report=False, extend_rubber_curves=False)
    rerun = [s[0] for s in b.stages if not s[1]]
    assert rerun and all(s.startswith("simulate") for s in rerun), b.stages  # only the passages
    text = simchair.compare(a, b)
    cli = subprocess.run([BINARY, "compare", a.out, b.out], capture_output=True, text=True, check=True)
    assert text.strip() == cli.stdout.strip() and "lead_in_angle_deg" in text
    grid = simchair.sweep(inst, {"hold_down_ring.lead_in_angle_deg": [5.0, 8.0]}, tmp_path / "sweep",
                          load_cases=[6])
    assert len(grid) == 4  # 2 points x 2 speeds
    lead_in = grid["hold_down_ring.lead_in_angle_deg"] if "hold_down_ring.lead_in_angle_deg" in grid else None
    assert lead_in is not None and sorted(set(lead_in)) == [5.0, 8.0]
    at5 = grid["C_abs_N"][(lead_in == 5.0) & (grid["speed_m_per_s"] == 2.6)]
    assert at5[0] == pytest.approx(rows["C_abs_N"][1], rel=1e-9)


def test_ctrl_c_stops_the_rubber_stage_and_it_writes_nothing(reference, tmp_path):
    """SIGINT 0.5 s into the reference's rubber stage (~5 s; the coarse variant's frictionless models
    take 0.6 s since their Cholesky is simplicial, session 15): KeyboardInterrupt at the models' next
    increment."""
    import os
    import signal
    import threading
    import time
    inst = reference
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        simchair.rubber(inst, tmp_path)
    stopped = time.perf_counter() - start
    timer.join()
    assert stopped < 2.5, stopped  # the whole stage takes 5-7 s here
    assert not (tmp_path / "hold_down_insert.csv").exists() and not (tmp_path / "guide_ring_cushion.csv").exists()


def test_ctrl_c_stops_a_run_and_its_directory_says_so(reference, tmp_path):
    """SIGINT 0.5 s into a cold run of the reference (its rubber stage ~5 s): KeyboardInterrupt, no
    summary, the marker says why."""
    import os
    import signal
    import threading
    import time
    inst = reference
    timer = threading.Timer(0.5, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        simchair.run(inst, tmp_path / "run", load_cases=[6], report=False, extend_rubber_curves=False)
    stopped = time.perf_counter() - start
    timer.join()
    assert stopped < 2.5, stopped  # the run takes 6-9 s here
    assert not (tmp_path / "run" / "summary.csv").exists()
    assert not (tmp_path / "run" / "rubber").exists()  # the stage stopped writes nothing
    assert (tmp_path / "run" / "run-incomplete.txt").exists()


def test_the_stages_and_run_on_the_reference_itself(reference, tmp_path):
    """The reference itself (the tests above use its coarse variant, for speed): `run`, then ring,
    rubber, fit_liner and combine from Python, every table equal number for number to the run's
    (the stages as `simchair run` runs them); compare of the run with itself finds no input that
    differs; a sweep of one point is the run's passage. About 40 s: two reference rubber stages."""
    r = simchair.run(reference, tmp_path / "run", load_cases=[6], speeds=[2.8], report=False,
                     extend_rubber_curves=False)
    assert len(r.summary) == 1 and r.summary["load_case_id"][0] == 6
    run = pathlib.Path(r.out)
    flat = tmp_path / "flat"
    made = {**simchair.ring(reference, flat), **simchair.rubber(reference, flat)}
    made.update(simchair.combine(reference, flat))
    made.update(simchair.fit_liner(reference))
    stage_of = {"guide_ring_k1": "ring", "hold_down_insert": "rubber", "guide_ring_cushion": "rubber",
                "liner_moment": "fit-liner"}
    assert {"hold_down_ring", "guide_ring_effective_offsets"} <= set(made)
    for name, table in made.items():
        ran = simchair.read_table(run / stage_of.get(name, "combine") / (name + ".csv"))
        assert table.columns == ran.columns, name
        assert np.array_equal(table.array(), ran.array()), name  # the same numbers, as written
    text = simchair.compare(run, run)
    assert "no input differs" in text.lower(), text
    grid = simchair.sweep(reference, {"hold_down_ring.lead_in_angle_deg": [reference.get(
        "hold_down_ring.lead_in_angle_deg")]}, tmp_path / "sweep", load_cases=[6])
    at = grid["speed_m_per_s"] == 2.8
    assert grid["C_abs_N"][at][0] == pytest.approx(r.summary["C_abs_N"][0], rel=1e-12)
