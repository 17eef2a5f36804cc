"""simchair from Python: the installation, every stage and passages as NumPy arrays.

    import simchair
    inst = simchair.Installation.load("data/reference/saloberkopf-like.toml")
    inst.set("hold_down_ring.lead_in_angle_deg", 8.0)   # checked as the TOML reader checks it
    tables = simchair.prepare_tables(inst, "work/tables")  # ring, rubber, fit-liner, combine
    p = simchair.simulate(inst, load_case=6, speed=2.6, tables="work/tables")
    p["MC_abs_Nm"].max(), p.peaks["MC_abs_Nm"], p.within_curves

SI units throughout (m, kg, s, N, Pa); angles in radians in tables, keys of the
file keep their _deg suffix. docs/python.md walks through it.
"""
from ._simchair import InputError, SolverError, __version__, read_table as _read_table
from ._installation import Installation
from ._table import Table
from ._calls import (Passage, RunResult, ring, rubber, fit_liner, combine, prepare_tables, simulate, run,
                     sweep, compare, input_hashes)

__all__ = ["InputError", "SolverError", "Installation", "Table", "Passage", "RunResult", "ring", "rubber",
           "fit_liner", "combine", "prepare_tables", "simulate", "run", "sweep", "compare", "input_hashes",
           "read_table", "__version__"]


def read_table(path):
    """A simchair table file (CSV with # metadata lines) as a Table."""
    return Table(_read_table(str(path)))
