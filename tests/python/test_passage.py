"""simulate: equal to `simchair simulate` of the same inputs to the last bit (the MAT file's
full doubles, summary.json's text); arrays share the passage's memory and outlive it; the
CLI's errors as InputError; Ctrl-C stops a passage."""
import gc
import json
import os
import signal
import subprocess
import threading
import time

import h5py
import numpy as np
import pytest

import simchair
from conftest import BINARY, REFERENCE, REFERENCE_TABLES


def cli_passage(tmp_path, load_case, speed, *extra):
    out = tmp_path / ("cli_lc%d" % load_case)
    subprocess.run([BINARY, "simulate", str(REFERENCE), "--load-case", str(load_case), "--speed", str(speed),
                    "--out", str(out), "--tables", str(REFERENCE_TABLES), "--timeseries-format", "mat",
                    "--full-timeseries", "--no-plot", "--entry-swing-phases", "0", *extra],
                   check=True, capture_output=True)
    with h5py.File(out / "timeseries.mat", "r") as f:
        columns = {n: np.asarray(f[n][()], dtype=np.float64)[0] for n in f if n not in ("units", "metadata")}
    return columns, (out / "summary.json").read_text()


@pytest.mark.parametrize("load_case,speed", [(6, 2.6), (1, 1.4), (5, 2.8)])
def test_simulate_equals_the_cli_to_the_last_bit(reference, tmp_path, load_case, speed):
    columns, summary_json = cli_passage(tmp_path, load_case, speed)
    p = simchair.simulate(reference, load_case, speed, tables=REFERENCE_TABLES)
    assert sorted(columns) == sorted(p.columns)
    for name, values in columns.items():
        mine = p[name]
        assert mine.dtype == np.float64 and mine.shape == values.shape, name
        # bit for bit: the same doubles, NaN nowhere
        assert np.array_equal(mine.view(np.uint64), values.view(np.uint64)), name
    # summary.json: the peaks, contacts, validity and the input hash, all but the wall time
    cli_summary, summary = json.loads(summary_json), dict(p.summary)
    wall = [k for k in summary["integrator"] if "time" in k]
    assert wall == ["compute_time_s"]
    for s in (cli_summary, summary):
        s["integrator"] = {k: v for k, v in s["integrator"].items() if k not in wall}
    assert summary == cli_summary
    assert p.within_curves is json.loads(summary_json)["within_curves"]


def test_a_passage_has_every_sample_and_its_summary(reference):
    p = simchair.simulate(reference, 6, 2.6, tables=REFERENCE_TABLES)
    t = p.t
    assert len(t) > 5000 and np.all(np.diff(t) > 0)
    assert np.allclose(np.diff(t)[:-1], 1e-3, rtol=1e-9)  # [simulation] output_interval 1 ms, every sample
    C_abs = np.sqrt(p["C_x_N"] ** 2 + p["C_y_N"] ** 2 + p["C_z_N"] ** 2)
    # the summary's peak from the dense output is at least the largest sample, and close to it
    assert p.peak("C_abs_N") >= C_abs.max() * (1 - 1e-12)
    assert p.peak("C_abs_N") == pytest.approx(C_abs.max(), rel=2e-3)
    assert [c["ring"] for c in p.contacts] and all(c["t_off_s"] > c["t_on_s"] for c in p.contacts)
    assert p.timeseries.units["MC_y_Nm"] == "N*m" and p.timeseries.meta["load_case"] == "6"


def test_columns_share_the_passages_memory_and_outlive_it(reference):
    p = simchair.simulate(reference, 6, 2.6, tables=REFERENCE_TABLES)
    phi, matrix = p["phi_rad"], p.timeseries.array()
    assert np.shares_memory(phi, matrix)  # a column is a view into the table's storage, not a copy
    assert np.shares_memory(p["phi_rad"], phi)
    assert not phi.flags.writeable and not phi.flags.owndata
    assert matrix.flags.f_contiguous and matrix.shape == (len(p.t), len(p.columns))
    expected = phi.copy()
    del p, matrix
    gc.collect()
    _ = [np.ones(100000) for _ in range(20)]  # reuse freed memory, were the storage gone
    assert np.array_equal(phi, expected)
    with pytest.raises(ValueError):
        phi[0] = 1.0


def test_tables_outlive_the_stage_call_and_its_folder(reference):
    k1 = simchair.ring(reference)["guide_ring_k1"]  # written to a temporary folder, removed since
    column = k1["k_rr_N_per_m"]
    del k1
    gc.collect()
    assert len(column) == 31 and np.all(column > 0)


def test_bad_input_is_the_clis_message(reference, tmp_path):
    with pytest.raises(simchair.InputError) as e:
        simchair.simulate(reference, 6, 0.0, tables=REFERENCE_TABLES)
    cli = subprocess.run([BINARY, "simulate", str(REFERENCE), "--load-case", "6", "--speed", "0", "--out",
                          str(tmp_path / "x"), "--tables", str(REFERENCE_TABLES), "--no-plot"],
                         capture_output=True, text=True)
    assert cli.returncode == 2 and cli.stderr.strip().endswith(str(e.value))
    with pytest.raises(simchair.InputError, match="no load case with id 7"):
        simchair.simulate(reference, 7, 2.6, tables=REFERENCE_TABLES)
    with pytest.raises(simchair.InputError, match="no_such_dir"):
        simchair.simulate(reference, 6, 2.6, tables=tmp_path / "no_such_dir")


def test_ctrl_c_stops_a_long_passage():
    """SIGINT 0.3 s into a passage of 12 entry phases at 0.2 m/s (~1.5 s): KeyboardInterrupt within the
    100 ms poll and a step, well before its end."""
    inst = simchair.Installation.load(REFERENCE)
    start = time.perf_counter()
    simchair.simulate(inst, 6, 0.2, tables=REFERENCE_TABLES, entry_swing_phases=12)
    full = time.perf_counter() - start
    assert full > 1.0, "the passage is too short to interrupt"
    timer = threading.Timer(0.3, os.kill, (os.getpid(), signal.SIGINT))
    timer.start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        simchair.simulate(inst, 6, 0.2, tables=REFERENCE_TABLES, entry_swing_phases=12)
    stopped = time.perf_counter() - start
    timer.join()
    assert stopped < 0.3 + 0.1 + 0.3 and stopped < 0.5 * full  # polled every 100 ms, one step after
