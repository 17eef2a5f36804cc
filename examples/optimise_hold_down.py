#!/usr/bin/python3
"""Where should the hold-down ring's insert sit, and how long should its lead-in be?

Past what the CLI does: scipy.optimize searches the insert's placement and its
lead-in for the smallest peak joint force |C| of load case 6 (the heaviest, most
outside-loaded chair) over the installation's rope speeds, subject to the empty
chair (load case 1) touching neither ring at the nominal speed and -- the ring's
purpose, without which the optimum is a ring moved out of reach -- load case 6
swinging outside no further than SWING_LIMIT_DEG (--swing-limit-deg).
docs/python.md walks through it.

Design variables (the insert's cone moved along its own normal, so its angle to
the head's path stays what it is):
  shift_mm      how far the insert's surface moves towards the hanger head (mm;
                > 0: the head meets it earlier, at a smaller outward swing)
  lead_in_deg   hold_down_ring.lead_in_angle_deg, the wheel angle over which the
                insert rises to its place after the entry

    PYTHONPATH=build/python python3 examples/optimise_hold_down.py [--work DIR] [--evaluations N]

The ring, rubber and fit-liner tables do not depend on the insert's place (the
rubber stage reads the insert's own geometry, not where it sits), so they are
made once in DIR (the rubber stage: 15-60 s); each evaluation reruns combine
(the hold-down table is made for the insert's place) and the passages, two at a
time on threads (the GIL is released).
"""
import argparse
import concurrent.futures
import math
import os
import sys
import time

import numpy as np
import scipy.optimize

import simchair

HERE = os.path.dirname(os.path.abspath(__file__))
REFERENCE = os.path.join(HERE, "..", "data", "reference", "saloberkopf-like.toml")
HEAVY_CASE, EMPTY_CASE = 6, 1
BOUNDS = [(-15.0, 10.0), (0.0, 15.0)]  # shift_mm, lead_in_deg
# A constraint violated is a peak this much larger per contact of the empty
# chair, and per degree of outward swing past the limit: Nelder-Mead walks
# back into the feasible region.
PENALTY_N = 1.0e5
PENALTY_N_PER_DEG = 2.0e4
# The outward swing of LC6 the station's clearances allow (ASSUMED, as the
# reference's geometry: its hold-down ring stops LC6 at 10.6 deg).
SWING_LIMIT_DEG = 12.0


class Study:
    """The objective: one combine and len(speeds) + 1 passages per design point."""

    def __init__(self, base, work, threads):
        self.base, self.work, self.pool = base, work, concurrent.futures.ThreadPoolExecutor(threads)
        self.passages = 0
        self.swing_limit_deg = None  # LC6's largest outward swing allowed; None: no limit
        # (shift_mm, lead_in_deg, peak |C| over speeds in N, empty chair touches, LC6 outward swing in deg)
        self.history = []
        r0, z0 = base.get("hold_down_ring.insert_radius"), base.get("hold_down_ring.insert_height")
        self.a = math.radians(base.get("hold_down_ring.insert_normal_deg"))
        self.S0 = (r0, z0)

    def design(self, shift_mm, lead_in_deg):
        """The installation with the insert moved by shift_mm along its normal n = -(cos a, sin a)."""
        s = 1e-3 * shift_mm
        inst = self.base.copy()
        inst.set("hold_down_ring.insert_radius", self.S0[0] - s * math.cos(self.a))
        inst.set("hold_down_ring.insert_height", self.S0[1] - s * math.sin(self.a))
        inst.set("hold_down_ring.lead_in_angle_deg", float(lead_in_deg))
        return inst

    def evaluate(self, shift_mm, lead_in_deg):
        inst = self.design(shift_mm, lead_in_deg)
        point = os.path.join(self.work, "point")
        os.makedirs(point, exist_ok=True)
        simchair.combine(inst, self.work, out=point)  # hold_down_ring.csv for this place
        for f in ("liner_moment.csv",):
            link = os.path.join(point, f)
            if not os.path.exists(link):
                os.symlink(os.path.join(self.work, f), link)
        jobs = [(HEAVY_CASE, v) for v in inst.speeds] + [(EMPTY_CASE, inst.speed)]
        runs = list(self.pool.map(lambda job: simchair.simulate(inst, job[0], job[1], tables=point), jobs))
        self.passages += len(runs)
        peak = max(p.peak("C_abs_N") for p in runs[:-1])
        touches = len(runs[-1].contacts)
        swing = max(-math.degrees(p.summary["phi_min_rad"]["value"]) for p in runs[:-1])
        self.history.append((shift_mm, lead_in_deg, peak, touches, swing))
        return peak, touches, swing, runs

    def feasible(self, touches, swing):
        return touches == 0 and (self.swing_limit_deg is None or swing <= self.swing_limit_deg + 1e-9)

    def objective(self, x):
        x = np.clip(x, [b[0] for b in BOUNDS], [b[1] for b in BOUNDS])
        try:
            peak, touches, swing, _ = self.evaluate(*x)
        except simchair.InputError as e:  # e.g. the head enters the insert with no lead-in to clear it
            print("  refused: %s" % str(e).splitlines()[0][:120])
            self.history.append((x[0], x[1], float("nan"), -1, float("nan")))
            return 2 * PENALTY_N
        excess = 0.0 if self.swing_limit_deg is None else max(0.0, swing - self.swing_limit_deg)
        print("  shift %6.2f mm  lead-in %5.2f deg: peak |C| %8.1f N, LC6 swings out %5.2f deg%s%s" %
              (x[0], x[1], peak, swing, "" if touches == 0 else "  (empty chair touches: %d)" % touches,
               "" if excess == 0 else "  (past the limit)"))
        return peak + PENALTY_N * touches + PENALTY_N_PER_DEG * excess


def tables_for(base, work):
    """ring, rubber and fit-liner once (reused while their input hashes match)."""
    hashes = simchair.input_hashes(base)
    made = True
    for stage, table in (("ring", "guide_ring_k1.csv"), ("rubber", "hold_down_insert.csv"),
                         ("fit-liner", "liner_moment.csv")):
        f = os.path.join(work, table)
        made = made and os.path.exists(f) and simchair.read_table(f).meta["input_hash"] == hashes[stage]
    if not made:
        print("ring, rubber and fit-liner tables into %s (once; the rubber stage takes a while)" % work)
        simchair.ring(base, work)
        simchair.rubber(base, work)
        simchair.fit_liner(base, work)


def plot(study, best, base_runs, best_runs, speeds, out_png):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.8))
    h = np.array([row for row in study.history if row[3] >= 0])
    feasible = np.array([study.feasible(t, w) for t, w in zip(h[:, 3], h[:, 4])])
    sc = left.scatter(h[feasible, 0], h[feasible, 1], c=h[feasible, 2] / 1e3, cmap="viridis", s=30)
    left.scatter(h[~feasible, 0], h[~feasible, 1], marker="x", c="red", label="infeasible")
    left.plot(*best, "k*", ms=16, label="optimum")
    left.plot(0, study.base.get("hold_down_ring.lead_in_angle_deg"), "ks", mfc="none", ms=10, label="reference")
    fig.colorbar(sc, ax=left, label="LC6 peak |C| over the speeds (kN)")
    left.set_xlabel("insert shift towards the head (mm)")
    left.set_ylabel("lead-in (deg of wheel)")
    left.set_title("the designs evaluated")
    left.legend(loc="best", fontsize=8)
    for runs, label, style in ((base_runs, "reference", "--"), (best_runs, "optimum", "-")):
        for p, v in zip(runs, speeds):
            if v == max(speeds):
                C = np.sqrt(p["C_x_N"] ** 2 + p["C_y_N"] ** 2 + p["C_z_N"] ** 2)
                right.plot(p.t, C / 1e3, style, label="%s, %.1f m/s" % (label, v))
    right.set_xlabel("t (s)")
    right.set_ylabel("|C| (kN), LC6")
    right.set_title("joint force at C over the passage")
    right.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out_png, dpi=110)
    print("plot: %s" % out_png)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--installation", default=REFERENCE)
    ap.add_argument("--work", default="results/optimise_hold_down")
    ap.add_argument("--evaluations", type=int, default=40, help="Nelder-Mead's budget of design points")
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--swing-limit-deg", type=float, default=SWING_LIMIT_DEG,
                    help="LC6's largest outward swing allowed, deg (default %(default)s, assumed; "
                         "negative: no limit, the empty chair's constraint alone)")
    ap.add_argument("--no-plot", action="store_true")
    args = ap.parse_args(argv)
    start = time.perf_counter()
    work = os.path.abspath(args.work)
    os.makedirs(work, exist_ok=True)
    base = simchair.Installation.load(args.installation)
    tables_for(base, work)
    t_tables = time.perf_counter() - start
    study = Study(base, work, args.threads)
    x0 = np.array([0.0, base.get("hold_down_ring.lead_in_angle_deg")])
    print("reference design:")
    base_peak, _, base_swing, base_runs = study.evaluate(*x0)
    study.swing_limit_deg = args.swing_limit_deg if args.swing_limit_deg >= 0 else None
    print("  peak |C| %.1f N; LC6 swings out %.2f deg; the limit: %s" %
          (base_peak, base_swing, "none" if study.swing_limit_deg is None else "%.2f deg" % study.swing_limit_deg))
    result = scipy.optimize.minimize(study.objective, x0, method="Nelder-Mead", bounds=BOUNDS,
                                     options={"maxfev": max(args.evaluations - 2, 1), "xatol": 0.2, "fatol": 5.0,
                                              "initial_simplex": [x0, x0 + [4.0, 0.0], x0 + [0.0, 4.0]]})
    # the best feasible point evaluated (Nelder-Mead's last simplex holds it, unless the budget ran out first)
    feasible = [h for h in study.history if h[3] >= 0 and study.feasible(h[3], h[4])]
    best = np.array(min(feasible, key=lambda h: h[2])[:2]) if feasible else x0
    print("Nelder-Mead: %s after %d evaluations" % (result.message, result.nfev))
    best_peak, touches, best_swing, best_runs = study.evaluate(*best)
    elapsed = time.perf_counter() - start
    print("optimum: shift %.2f mm (insert_radius %.6f m, insert_height %.6f m), lead-in %.2f deg" %
          (best[0], study.design(*best).get("hold_down_ring.insert_radius"),
           study.design(*best).get("hold_down_ring.insert_height"), best[1]))
    print("LC6 peak |C| over %s m/s: %.1f N (reference %.1f N, %+.1f %%); LC6 swings out %.2f deg "
          "(reference %.2f deg); empty chair touches: %d" %
          (base.speeds, best_peak, base_peak, 100 * (best_peak / base_peak - 1), best_swing, base_swing, touches))
    print("%d design points, %d passages, %.1f s (tables %.1f s, the search %.1f s: %.3f s a passage)" %
          (len(study.history), study.passages, elapsed, t_tables, elapsed - t_tables,
           (elapsed - t_tables) / max(study.passages, 1)))
    if not args.no_plot:
        plot(study, best, base_runs, best_runs, base.speeds, os.path.join(work, "optimise_hold_down.png"))
    study.design(*best).save(os.path.join(work, "optimum.toml"))
    print("the optimum's installation: %s" % os.path.join(work, "optimum.toml"))
    return 0 if study.feasible(touches, best_swing) else 1


if __name__ == "__main__":
    sys.exit(main())
