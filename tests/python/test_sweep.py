"""formation.sweep on local cores: rows = the C++ sweep's, threads = serial, resumption."""

import json
import os

import pytest

import formation
from formation import _formation


def grid(pentagon, n_delays=5):
    base = {"model": pentagon, "duration": 2}
    return base, {"gain_scale": [0.5, 1.0], "delay": [f"const:{0.05 * i:g}" for i in range(n_delays)]}


def flights():
    return _formation._sweep_flights_flown()


def test_a_sweep_has_one_row_per_case_with_the_case_parameters(pentagon):
    base, cases = grid(pentagon, 2)
    table = formation.sweep(base, cases, threads=2, progress=False)
    assert len(table) == 4
    assert table["id"].is_unique
    # Grid keys vary in sorted order, the last fastest (src/sweep.h).
    assert list(table["delay"]) == ["const:0", "const:0", "const:0.05", "const:0.05"]
    assert list(table["gain_scale"]) == [0.5, 1.0] * 2
    assert list(table.columns) == _formation._sweep_columns(False)
    # A row is the flight of its case: the same numbers as simulate with those parameters.
    fleet = formation.load_fleet(pentagon)
    k = [0.5 * g for g in fleet.gains]
    summary = fleet.simulate(duration=2, gains=k, delay="const:0.05").summary
    assert table.loc[2, "formation_error_m"] == summary["final"]["formation_error_m"]
    assert table.loc[2, "diverged"] == summary["diverged"]


def test_a_loss_sweep_flies_each_case_over_its_network(pentagon):
    base = {"model": pentagon, "duration": 2, "delay": "const:0.01"}
    losses = [{"broadcast_rate": 20, "loss": f"bernoulli:{p}:2"} for p in (0.1, 0.4)]
    table = formation.sweep(base, {"network": losses}, threads=2, progress=False)
    assert list(table["loss"]) == ["bernoulli:0.1:2", "bernoulli:0.4:2"]
    assert table.loc[0, "packets_lost"] < table.loc[1, "packets_lost"]
    fleet = formation.load_fleet(pentagon)
    summary = fleet.simulate(duration=2, delay="const:0.01", network=losses[1]).summary
    assert table.loc[1, "formation_error_m"] == summary["final"]["formation_error_m"]
    assert table.loc[1, "max_age_s"] == summary["network"]["max_age_s"]
    with pytest.raises(formation.InputError, match="case 0: network: unknown key 'rate'"):
        formation.sweep(base, [{"network": {"rate": 20}}], progress=False)


def test_a_bad_case_is_an_input_error_before_any_flight(pentagon):
    before = flights()
    with pytest.raises(formation.InputError, match="case 1: gain_scale"):
        formation.sweep({"model": pentagon, "duration": 1}, [{"gain_scale": 1}, {"gain_scale": -1}],
                        progress=False)
    assert flights() == before
    # Its twin: the same sweep with a positive scale flies.
    assert len(formation.sweep({"model": pentagon, "duration": 1},
                               [{"gain_scale": 1}, {"gain_scale": 2}], progress=False)) == 2


def test_threads_give_the_serial_results(pentagon):
    base, cases = grid(pentagon)
    serial = formation.sweep(base, cases, threads=1, progress=False)
    threaded = formation.sweep(base, cases, threads=2, progress=False)
    assert threaded.equals(serial)


def test_an_interrupted_sweep_resumes_without_flying_a_case_twice(pentagon, tmp_path):
    base, cases = grid(pentagon)  # 10 cases
    journal = tmp_path / "sweep.jsonl"

    class Interrupt(Exception):
        pass

    def stop_after_three(row, done, total):
        if done == 3:
            raise Interrupt()

    before = flights()
    with pytest.raises(Interrupt):
        formation.sweep(base, cases, out=str(journal), threads=2, progress=stop_after_three)
    flown_first = flights() - before
    lines = journal.read_text().splitlines()
    assert 3 <= len(lines) == flown_first < 10  # every finished flight is in the journal

    before = flights()
    resumed = formation.sweep(base, cases, out=str(journal), threads=2, progress=False)
    assert flights() - before == 10 - len(lines)  # only the cases not in the journal
    ids = [json.loads(line)["id"] for line in journal.read_text().splitlines()]
    assert len(ids) == 10 and len(set(ids)) == 10
    assert resumed.equals(formation.sweep(base, cases, threads=2, progress=False))

    # A third run flies nothing.
    before = flights()
    assert len(formation.sweep(base, cases, out=str(journal), progress=False)) == 10
    assert flights() == before


def test_a_progress_callback_returning_false_stops_the_sweep(pentagon, tmp_path):
    base, cases = grid(pentagon)
    table = formation.sweep(base, cases, threads=1, progress=lambda row, done, total: done < 4)
    assert len(table) == 4


def test_a_sweep_takes_a_path_or_a_fleet_as_its_base(pentagon, tmp_path):
    # The case: sweep("models/pentagon5.xml", cases), and the same with a Fleet.
    cases = [{"duration": 1}, {"duration": 1, "delay": "const:0.1"}]
    by_dict = formation.sweep({"model": pentagon}, cases, threads=1, progress=False)
    by_path = formation.sweep(pentagon, cases, threads=1, progress=False)
    fleet = formation.load_fleet(pentagon)
    by_fleet = formation.sweep(fleet, cases, threads=1, progress=False)
    assert list(by_path["model"]) == [pentagon] * 2
    assert by_path.equals(by_dict) and by_fleet.equals(by_dict)
    # A case's model may be a Fleet too.
    one = formation.sweep({}, [{"model": fleet, "duration": 1}], threads=1, progress=False)
    assert one.loc[0, "id"] == by_dict.loc[0, "id"]
    # A shipped fleet's name is found from any folder, as --model finds it.
    cwd = os.getcwd()
    try:
        os.chdir(tmp_path)
        by_name = formation.sweep("models/pentagon5.xml", cases, threads=1, progress=False)
    finally:
        os.chdir(cwd)
    assert list(by_name["model"]) == [fleet.source] * 2
    assert list(by_name["formation_error_m"]) == list(by_dict["formation_error_m"])
    with pytest.raises(formation.InputError, match="^model 'nowhere.xml': no such fleet file"):
        formation.sweep("nowhere.xml", cases, progress=False)
    # The twin: a base that is none of these is refused by its keyword.
    with pytest.raises(formation.InputError, match="^base: expected a dict of overrides, a fleet"):
        formation.sweep(5, cases, progress=False)


def test_sweep_errors_name_the_keys_not_the_flags(pentagon):
    with pytest.raises(formation.InputError) as error:
        formation.sweep(pentagon, [{"duration": 1, "network": {"loss": "bernoulli:0.1"}}],
                        progress=False)
    assert str(error.value).startswith("sweep: case 0: network['loss']: needs packets: a "
                                       "network['broadcast_rate'] > 0"), str(error.value)
    # Its twin: with packets the same case flies.
    table = formation.sweep(pentagon, [{"duration": 1, "network": {"loss": "bernoulli:0.1",
                                                                   "broadcast_rate": 20}}],
                            progress=False)
    assert table.loc[0, "loss"] == "bernoulli:0.1"
