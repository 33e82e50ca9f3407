#!/usr/bin/env python3
"""Flights per second of one sweep on 1 core, on the local pool, with Python threads and on a
2-worker Dask cluster (issue 13). Reports, never asserts: the machine may be shared.

    PYTHONPATH=build/python /usr/bin/python3 bench/sweep_bench.py [--cases 200] [--duration 10]

Run from the source tree (the sweep's model path is relative to it). The four runs fly the same
cases and must give the same table (checked). The Dask cluster's start-up is timed apart.
"""

import argparse
import concurrent.futures
import os
import time

import formation


def cases(n, duration):
    # n distinct cases: gain scales x constant delays, all flown with the pentagon.
    delays = 10
    scales = max(1, (n + delays - 1) // delays)
    grid = {
        "gain_scale": [round(0.5 + 1.5 * i / max(1, scales - 1), 6) for i in range(scales)],
        "delay": [f"const:{0.03 * i:g}" for i in range(delays)],
    }
    return {"duration": duration}, grid


def timed(label, n, run):
    # The load average beside each figure: on a shared machine it bounds what two cores can give.
    start = time.perf_counter()
    table = run()
    seconds = time.perf_counter() - start
    print(f"{label:<34} {n} flights in {seconds:7.2f} s: {n / seconds:7.2f} flights/s "
          f"(load average {os.getloadavg()[0]:.1f})", flush=True)
    return table, n / seconds


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--cases", type=int, default=200)
    parser.add_argument("--duration", type=float, default=10.0, help="simulated s per flight")
    parser.add_argument("--no-dask", action="store_true")
    args = parser.parse_args()
    base, grid = cases(args.cases, args.duration)
    all_cases = formation._sweep.expand_sweep(base, grid)[: args.cases]
    case_list = [{k: c[k] for k in ("gain_scale", "delay")} for c in all_cases]
    n = len(case_list)
    print(f"{n} cases, pentagon5, {args.duration:g} s each; {os.cpu_count()} CPUs, load average "
          f"{os.getloadavg()[0]:.2f} at the start")

    serial, one = timed("1 core (C++ pool, 1 thread)", n,
                        lambda: formation.sweep(base, case_list, threads=1, progress=False))
    pool, two = timed("2 cores (C++ pool, 2 threads)", n,
                      lambda: formation.sweep(base, case_list, threads=2, progress=False))
    fleet = formation.load_fleet("models/pentagon5.xml")
    k = fleet.gains

    def python_threads():
        def fly(c):
            return fleet.simulate(duration=args.duration,
                                  gains=[c["gain_scale"] * g for g in k], delay=c["delay"],
                                  telemetry_rate=100).summary
        with concurrent.futures.ThreadPoolExecutor(max_workers=2) as threads:
            return list(threads.map(fly, case_list))

    _, py2 = timed("2 Python threads (simulate)", n, python_threads)
    assert pool.equals(serial), "the pool's table differs from the serial one"
    print(f"local pool speed-up over 1 core: {two / one:.2f}x (target >= 1.8x); "
          f"Python threads: {py2 / one:.2f}x")

    if args.no_dask:
        return
    import distributed

    start = time.perf_counter()
    cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                       host="127.0.0.1", dashboard_address=None)
    client = distributed.Client(cluster)
    print(f"Dask LocalCluster (2 workers x 1 thread) up in {time.perf_counter() - start:.2f} s")
    try:
        dask_table, dask = timed("2-worker Dask cluster", n,
                                 lambda: formation.sweep(base, case_list, client=client,
                                                         progress=False))
        assert dask_table.equals(serial), "the cluster's table differs from the serial one"
        print(f"Dask speed-up over 1 core: {dask / one:.2f}x")
    finally:
        client.close()
        cluster.close()


if __name__ == "__main__":
    main()
