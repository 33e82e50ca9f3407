"""formation.sweep on a real Dask cluster: two worker processes, one killed mid-sweep."""

import json
import os
import signal

import pytest

import formation

distributed = pytest.importorskip("distributed")


@pytest.fixture
def client(tmp_path):
    cluster = distributed.LocalCluster(n_workers=2, processes=True, threads_per_worker=1,
                                       host="127.0.0.1", dashboard_address=None,
                                       local_directory=str(tmp_path / "dask"))
    client = distributed.Client(cluster)
    yield client
    client.close()
    cluster.close()


def forty_cases(pentagon):
    base = {"model": pentagon, "duration": 10}
    return base, {"gain_scale": [0.5, 0.75, 1.0, 1.25], "delay": [f"const:{0.04 * i:g}" for i in range(10)]}


def test_a_killed_worker_loses_no_case_and_repeats_none(pentagon, client, tmp_path):
    base, grid = forty_cases(pentagon)
    journal = tmp_path / "dask.jsonl"
    killed = {}

    def kill_a_busy_worker_after_ten(row, done, total):
        if done == 10:
            pids = client.run(os.getpid)  # {worker address: pid}
            busy = {w: keys for w, keys in client.processing().items() if keys}
            worker = sorted(busy)[0]
            killed.update(worker=worker, in_flight=list(busy[worker]))
            os.kill(pids[worker], signal.SIGKILL)
        return True

    table = formation.sweep(base, grid, client=client, out=str(journal),
                            progress=kill_a_busy_worker_after_ten)

    assert killed["in_flight"], "the killed worker had no case in flight"
    assert len(table) == 40 and table["id"].is_unique
    ids = [json.loads(line)["id"] for line in journal.read_text().splitlines()]
    assert sorted(ids) == sorted(table["id"])  # every case appended exactly once
    serial = formation.sweep(base, grid, threads=1, progress=False)
    assert table.equals(serial)
