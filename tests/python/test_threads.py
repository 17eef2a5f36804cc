"""Long calls release the GIL: two threads running passages take clearly less wall time than
the same passages one after the other (ctest RUN_SERIAL: no other test beside it on CI's two cores)."""
import os
import threading
import time

import simchair
from conftest import REFERENCE, REFERENCE_TABLES

PASSAGES = [(4, 2.6), (5, 2.6), (6, 2.6), (6, 2.8)] * 4  # ~0.7 s a set


def passages(inst, results, key, done=None):
    try:
        results[key] = [simchair.simulate(inst, lc, v, tables=REFERENCE_TABLES) for lc, v in PASSAGES]
    finally:
        if done is not None:
            done.set()  # also when simulate raises: the watcher below must not wait for ever


def test_python_runs_while_a_passage_runs():
    """A thread counting in Python while a passage runs on another makes progress throughout."""
    inst = simchair.Installation.load(REFERENCE)
    results, done, ticks = {}, threading.Event(), []
    worker = threading.Thread(target=passages, args=(inst, results, 0, done))
    worker.start()
    while not done.is_set():
        ticks.append(time.perf_counter())
        time.sleep(0.002)
    worker.join()
    assert 0 in results, "the passages raised (see the thread's traceback above)"
    assert len(results[0]) == len(PASSAGES)
    gaps = [b - a for a, b in zip(ticks, ticks[1:])]
    assert len(ticks) > 50 and max(gaps) < 0.1, max(gaps)  # a held GIL would stall it for a whole passage


def test_two_threads_take_clearly_less_wall_time_than_one_after_the_other():
    if len(os.sched_getaffinity(0)) < 2:
        import pytest
        pytest.skip("one core: threads cannot overlap")
    inst = simchair.Installation.load(REFERENCE)
    warm = [threading.Thread(target=passages, args=(inst, {}, k)) for k in "wx"]  # tables cached, arenas made
    for t in warm:
        t.start()
    for t in warm:
        t.join()
    ratios = []
    for _ in range(3):  # the best of three trials: the machine is shared
        results = {}
        start = time.perf_counter()
        passages(inst, results, "a")
        passages(inst, results, "b")
        sequential = time.perf_counter() - start
        threads = [threading.Thread(target=passages, args=(inst, results, k)) for k in ("c", "d")]
        start = time.perf_counter()
        for t in threads:
            t.start()
        for t in threads:
            t.join()
        parallel = time.perf_counter() - start
        for k in "bcd":  # the same numbers from every thread
            assert [p.summary["peaks"] == q.summary["peaks"] for p, q in zip(results["a"], results[k])] == \
                [True] * len(PASSAGES)
        ratios.append(parallel / sequential)
        print("[threads] sequential %.3f s, two threads %.3f s: ratio %.2f" % (sequential, parallel, ratios[-1]))
    # ideal 0.5 on two free cores; 0.8 leaves room for a shared machine, and a held GIL gives >= 1
    assert min(ratios) < 0.8, ratios
