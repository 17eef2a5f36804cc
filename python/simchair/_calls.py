"""The stages, the passage and the commands (docs/python.md)."""
import contextlib
import json
import os
import tempfile

from . import _simchair
from ._installation import Installation
from ._table import Table


def _tables(d):
    return {name: Table(handle) for name, handle in d.items()}


@contextlib.contextmanager
def _out_dir(out):
    """`out`, or a temporary directory removed afterwards (the tables are then in memory only)."""
    if out is not None:
        yield os.fspath(out)
        return
    with tempfile.TemporaryDirectory(prefix="simchair-") as d:
        yield d


def ring(inst, out=None, plot=False, verbose=False):
    """`simchair ring`: the guide ring's steel stiffness k1 -> {"guide_ring_k1": Table}."""
    with _out_dir(out) as d:
        return _tables(_simchair._ring(inst._h, d, plot, verbose))


def rubber(inst, out=None, jobs=0, verbose=False):
    """`simchair rubber`: the insert's and the cushion's contact curves (the long stage: minutes)."""
    with _out_dir(out) as d:
        return _tables(_simchair._rubber(inst._h, d, jobs, verbose))


def fit_liner(inst, out=None, allow_tension_extrapolation=False, verbose=False):
    """`simchair fit-liner`: the liner's righting moment (Eq. 2) -> {"liner_moment": Table}."""
    with _out_dir(out) as d:
        return _tables(_simchair._fit_liner(inst._h, d, allow_tension_extrapolation, verbose))


def combine(inst, tables, out=None, verbose=False):
    """`simchair combine`: the ring's and the rubber's tables in the folder `tables` in series."""
    with _out_dir(out) as d:
        return _tables(_simchair._combine(inst._h, os.fspath(tables), d, verbose))


def prepare_tables(inst, out, rubber_tables=None, verbose=False):
    """ring, rubber, fit-liner and combine into the folder `out`: the tables simulate reads.

    rubber_tables: a folder holding hold_down_insert.csv and guide_ring_cushion.csv
    made for this installation, copied instead of running the rubber stage again.
    """
    import shutil
    out = os.fspath(out)
    result = {}
    result.update(ring(inst, out, verbose=verbose))
    if rubber_tables is None:
        result.update(rubber(inst, out, verbose=verbose))
    else:
        for f in ("hold_down_insert.csv", "guide_ring_cushion.csv"):
            shutil.copyfile(os.path.join(os.fspath(rubber_tables), f), os.path.join(out, f))
    result.update(fit_liner(inst, out, verbose=verbose))
    result.update(combine(inst, out, out, verbose=verbose))
    return result


def _table_files(tables):
    """The three tables of a passage: in the folder itself, or a run's layout (DIR/fit-liner, DIR/combine)."""
    d = os.fspath(tables)
    run_layout = os.path.isdir(os.path.join(d, "combine"))
    liner = os.path.join(d, "fit-liner" if run_layout else "", "liner_moment.csv")
    hold_down = os.path.join(d, "combine" if run_layout else "", "hold_down_ring.csv")
    guide_ring = os.path.join(d, "combine" if run_layout else "", "guide_ring_effective_offsets.csv")
    return liner, hold_down, guide_ring


class Passage:
    """One passage: its time series (every sample, full doubles) and summary.json.

    p["MC_abs_Nm"] a column (read-only, shares the passage's memory), p.timeseries
    the Table, p.t the time in s; p.summary summary.json as a dict, p.peaks its
    peaks by column, p.contacts the ring contacts, p.within_curves and
    p.on_the_steel its validity (README "Exit status").
    """

    def __init__(self, handle):
        self._h = handle
        self.timeseries = Table(handle.timeseries)
        self.summary = json.loads(handle.summary_json)

    def __getitem__(self, column):
        return self.timeseries[column]

    @property
    def columns(self):
        return self.timeseries.columns

    @property
    def t(self):
        return self.timeseries["t_s"]

    @property
    def peaks(self):
        """summary.json's peaks by column ("C_abs_N": {"value", "t_s", ...})."""
        return self.summary["peaks"]

    @property
    def contacts(self):
        return self.summary["ring_contacts"]

    @property
    def within_curves(self):
        return bool(self.summary["within_curves"])

    @property
    def on_the_steel(self):
        return self.summary["on_the_steel"]

    def peak(self, column):
        """The peak's value of a load column ("MC_abs_Nm")."""
        return self.peaks[column]["value"]

    def summary_json(self):
        """summary.json's text, as `simchair simulate` writes it."""
        return self._h.summary_json

    def __repr__(self):
        return "<simchair.Passage LC%s at %s m/s: %d samples>" % (self.summary["load_case"],
                                                                  self.summary["speed_m_per_s"], len(self.timeseries))


def simulate(inst, load_case, speed, tables, entry_swing_phases=0, hold_down_ring=True, guide_ring=True,
             lift=None, phi0_deg=None, beta0_deg=None, chi0_deg=None, dt_out=None, accept_table_mismatch=False,
             liner_table=None, hold_down_table=None, guide_ring_table=None):
    """`simchair simulate --full-timeseries` of one load case at `speed` m/s, kept in memory.

    tables: the folder holding liner_moment.csv, hold_down_ring.csv and
    guide_ring_effective_offsets.csv (prepare_tables' out, or a run's folder);
    *_table override one file. entry_swing_phases=None takes [simulation]'s.
    The GIL is released while it runs (threads run passages in parallel);
    Ctrl-C stops it at its next integrator step (KeyboardInterrupt).
    """
    liner, hold_down, guide = _table_files(tables)
    arguments = dict(load_case=int(load_case), speed=float(speed),
                     liner_table=os.fspath(liner_table or liner), hold_down_table=os.fspath(hold_down_table or hold_down),
                     guide_ring_table=os.fspath(guide_ring_table or guide), hold_down_ring=bool(hold_down_ring),
                     guide_ring=bool(guide_ring), entry_swing_phases=entry_swing_phases, lift=lift,
                     phi0_deg=phi0_deg, beta0_deg=beta0_deg, chi0_deg=chi0_deg, dt_out=dt_out,
                     accept_table_mismatch=bool(accept_table_mismatch))
    return Passage(_simchair._simulate(inst._h, arguments))


@contextlib.contextmanager
def _installation_file(inst):
    """The file the installation reads as: its own when unedited, else a saved copy."""
    if isinstance(inst, (str, os.PathLike)):
        yield os.fspath(inst)
    elif not inst.edited:
        yield os.fspath(inst.source)
    else:
        with tempfile.TemporaryDirectory(prefix="simchair-") as d:
            f = os.path.join(d, os.path.basename(os.fspath(inst.source)))
            inst.save(f)
            yield f


class RunResult:
    """What `simchair run` made: out, summary (summary.csv as a Table), stages [(name, reused, s)], validity."""

    def __init__(self, out, outcome):
        self.out = out
        self.stages = [tuple(s) for s in outcome["stages"]]
        self.summary = Table(_simchair.read_table(str(outcome["summary_csv"])))
        self.report_html = str(outcome["report_html"])
        self.passages_beyond_curves = list(outcome["passages_beyond_curves"])
        self.rubber_extensions = list(outcome["rubber_extensions"])

    @property
    def within_curves(self):
        """False where `simchair run` exits 5: some passage left a table's computed range."""
        return not self.passages_beyond_curves

    def __fspath__(self):
        return self.out

    def __repr__(self):
        return "<simchair.RunResult %s: %d summary rows>" % (self.out, len(self.summary))


def run(inst, out, force=False, jobs=0, speeds=(), load_cases=(), report=True, full_timeseries=False,
        timeseries_format="csv", allow_tension_extrapolation=False, extend_rubber_curves=True, verbose=False):
    """`simchair run` into `out`: every stage, incrementally. inst: an Installation or a file."""
    arguments = dict(force=force, jobs=jobs, speeds=[float(s) for s in speeds], load_cases=[int(i) for i in load_cases],
                     report=report, full_timeseries=full_timeseries, timeseries_format=timeseries_format,
                     allow_tension_extrapolation=allow_tension_extrapolation,
                     extend_rubber_curves=extend_rubber_curves, verbose=verbose)
    out = os.fspath(out)
    with _installation_file(inst) as f:
        return RunResult(out, _simchair._run(f, out, arguments))


def sweep(inst, grid, out, load_cases=(), jobs=0, verbose=False):
    """`simchair sweep` of grid {dotted key: [values]} (the last key varies fastest) -> sweep.csv as a Table."""
    keys = list(grid)
    values = [[float(v) for v in grid[k]] for k in keys]
    with _installation_file(inst) as f:
        csv = _simchair._sweep(f, keys, values, [int(i) for i in load_cases], os.fspath(out), jobs, verbose)
    return Table(_simchair.read_table(str(csv)))


def compare(a, b, out=None, common_only=False, verbose=False):
    """`simchair compare A B`: the verdict and why, as text; with out also the report there."""
    return _simchair._compare(os.fspath(a), os.fspath(b), os.fspath(out) if out is not None else "", common_only,
                              verbose)


def input_hashes(inst, tables=None):
    """Every stage's input hash (the simulate stage per load case at rope.speed with the tables of `tables`)."""
    d = os.fspath(tables) if tables is not None else os.path.join(os.path.dirname(os.fspath(inst.source)),
                                                                   "no-such-dir")
    return dict(inst._h.stage_hashes(d))
