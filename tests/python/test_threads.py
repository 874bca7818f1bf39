"""Two ridersim.run calls in two Python threads simulate at the same time (the GIL is released) and
give the same numbers as one alone."""

import threading
import time

import ridersim
from conftest import SHORT, without_wall_times

SETTINGS = {"duration_s": 2}


def timed_run():
    start = time.monotonic()
    run = ridersim.run(SHORT, set=SETTINGS)
    return run, time.monotonic() - start


def test_two_threads_simulate_concurrently():
    alone, one = timed_run()
    runs = [None, None]

    def worker(i):
        runs[i] = timed_run()[0]

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(2)]
    start = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    both = time.monotonic() - start
    simulated = [r.simulation_wall for r in runs]
    overlap = min(end for _, end in simulated) - max(begin for begin, _ in simulated)
    shorter = min(end - begin for begin, end in simulated)
    print(f"one run {one:.2f} s; two in two threads {both:.2f} s ({both / one:.2f} x one); "
          f"their simulations overlap {overlap:.2f} s of the shorter's {shorter:.2f} s")
    # Wall times on a shared machine are noise; the overlap is not: a call holding the GIL would make
    # the second simulation start after the first had ended.
    assert overlap > 0.5 * shorter
    for run in runs:
        assert without_wall_times(run.summary) == without_wall_times(alone.summary)
        assert run.timeseries.equals(alone.timeseries)
