"""formation as a Python module: fleets, flights and the CLI's numbers and messages."""

import concurrent.futures
import csv
import json
import subprocess

import numpy as np
import pandas
import pytest

import formation


def run_cli(formation_cli, *args, cwd):
    return subprocess.run([formation_cli, *args], cwd=cwd, capture_output=True, text=True)


def test_load_fleet_has_the_files_formation(pentagon):
    fleet = formation.load_fleet(pentagon)
    assert fleet.drones == ["d1", "d2", "d3", "d4", "d5"]
    assert len(fleet) == 5
    # The paper's graph (models/README.md): N1={2}, N2={3,5}, N3={4}, N4={1}, N5={3}.
    assert fleet.neighbours == {"d1": ["d2"], "d2": ["d3", "d5"], "d3": ["d4"], "d4": ["d1"],
                                "d5": ["d3"]}
    assert fleet.informed == ["d2", "d5"]
    assert fleet.offsets.shape == (5, 2)
    assert fleet.delay == "sin2:0.15"
    assert fleet.delay_rate_bound == 0.5
    assert list(fleet.gains) == [0.3269, 1.191, 2.325, 0.9025]
    assert fleet.masses == pytest.approx([1.5] * 5)


def test_a_missing_fleet_is_an_input_error(tmp_path):
    with pytest.raises(formation.InputError, match="no such fleet file"):
        formation.load_fleet(str(tmp_path / "nowhere.xml"))


def test_simulate_gives_the_clis_summary(pentagon, formation_cli, tmp_path):
    flags = dict(duration=4, gains="1,3,4,4", delay="const:0.2", telemetry_rate=50)
    completed = run_cli(
        formation_cli, "run", "--model", pentagon, "--duration", "4", "--gains", "1,3,4,4",
        "--delay", "const:0.2", "--telemetry-rate", "50", "--telemetry", str(tmp_path / "run.csv"),
        "--summary", str(tmp_path / "summary.json"), cwd=tmp_path)
    assert completed.returncode == 0, completed.stderr
    cli_summary = json.loads((tmp_path / "summary.json").read_text())

    result = formation.load_fleet(pentagon).simulate(**flags)

    assert result.summary == cli_summary  # every key, every number identical
    assert not result.diverged
    # The telemetry: the CSV's columns and rows, float64 throughout.
    with open(tmp_path / "run.csv") as f:
        rows = list(csv.reader(f))
    assert result.columns == rows[0]
    frame = result.telemetry
    assert isinstance(frame, pandas.DataFrame)
    assert list(frame.columns) == rows[0]
    assert all(dtype == np.float64 for dtype in frame.dtypes)
    assert result.array.dtype == np.float64
    assert not any(c.endswith(("_aoi", "_lost")) for c in result.columns)  # continuous reading
    assert result.array.shape == (len(rows) - 1, 2 + 8 * 5 + 1)  # and min_clearance
    np.testing.assert_allclose(result.array, np.array(rows[1:], dtype=float), rtol=1e-6, atol=1e-9)
    assert result.states.shape == (len(rows) - 1, 5, 8)
    assert result.t[0] == 0.0


def test_simulate_flies_an_event_schedule(pentagon):
    fleet = formation.load_fleet(pentagon)
    result = fleet.simulate(duration=30, events="20 fail d3")
    events = result.summary["events"]
    assert [e["entry"] for e in events] == ["20 fail d3"]
    assert "d2 hears d4" in events[0]["change"]
    assert result.telemetry["d3_status"].iloc[0] == 0
    assert result.telemetry["d3_status"].iloc[-1] == 1
    # No schedule: no status columns, the flight of the file alone.
    assert "d3_status" not in fleet.simulate(duration=1, events="").telemetry
    # Its twin: a bad entry is refused by the keyword's name.
    with pytest.raises(formation.InputError, match="^events: entry '20 fail d9'"):
        fleet.simulate(duration=30, events="20 fail d9")


def test_simulate_with_a_list_of_gains_flies_the_same_as_their_text(pentagon):
    fleet = formation.load_fleet(pentagon)
    assert (fleet.simulate(duration=1, gains=[1, 3, 4, 4.5]).summary ==
            fleet.simulate(duration=1, gains="1,3,4,4.5").summary)


@pytest.mark.parametrize("gains", ["1,-3,4,4", "1,3,4"])
def test_a_bad_gain_is_an_input_error_with_the_clis_message(gains, pentagon, formation_cli,
                                                            tmp_path):
    completed = run_cli(formation_cli, "run", "--model", pentagon, "--duration", "1", "--gains",
                        gains, "--telemetry", str(tmp_path / "run.csv"), "--summary",
                        str(tmp_path / "summary.json"), cwd=tmp_path)
    assert completed.returncode == 2
    cli_message = completed.stderr.strip().removeprefix("formation: ")
    assert cli_message.startswith("--gains")

    with pytest.raises(formation.InputError) as error:
        formation.load_fleet(pentagon).simulate(duration=1, gains=gains)
    # The CLI's message, naming the keyword the caller wrote.
    assert str(error.value) == "gains" + cli_message.removeprefix("--gains")


def test_a_good_gain_passes(pentagon):
    # The twin of the bad gain: the same call with four positive gains flies.
    result = formation.load_fleet(pentagon).simulate(duration=1, gains="1,3,4,4")
    assert result.summary["gains"] == [1, 3, 4, 4]


def test_divergence_is_a_result_not_an_exception(pentagon):
    # The pentagon's exact constant-delay margin at the hand-picked gains is far below 1.5 s.
    result = formation.load_fleet(pentagon).simulate(duration=40, gains="1,3,4,4",
                                                     delay="const:1.5", telemetry_rate=10)
    assert result.diverged
    assert result.summary["divergence_reason"]


def test_network_matches_the_cli_flags(pentagon, formation_cli, tmp_path):
    network = {"broadcast_rate": 20, "loss": "bernoulli:0.2:2", "jitter": "uniform:0:0.02",
               "links": "d5->d2 latency=const:0.2"}
    result = formation.load_fleet(pentagon).simulate(duration=3, network=network)
    completed = run_cli(
        formation_cli, "run", "--model", pentagon, "--duration", "3", "--broadcast-rate", "20",
        "--loss", "bernoulli:0.2:2", "--jitter", "uniform:0:0.02", "--links",
        "d5->d2 latency=const:0.2", "--telemetry", str(tmp_path / "run.csv"), "--summary",
        str(tmp_path / "summary.json"), cwd=tmp_path)
    assert completed.returncode == 0, completed.stderr
    assert result.summary == json.loads((tmp_path / "summary.json").read_text())
    assert result.summary["network"]["packets_lost"] > 0
    # The age-of-information columns, as in the CSV: after the drones' states, N_aoi, N_lost, then
    # min_clearance.
    csv_frame = pandas.read_csv(tmp_path / "run.csv")
    assert list(result.telemetry.columns) == list(csv_frame.columns)
    assert result.columns[-11:-1] == [f"d{i}_{c}" for i in range(1, 6) for c in ("aoi", "lost")]
    assert result.columns[-1] == "min_clearance"
    assert np.allclose(result.telemetry.to_numpy(), csv_frame.to_numpy(), rtol=1e-11, atol=1e-12)
    lost = sum(result.telemetry[f"d{i}_lost"].iloc[-1] for i in range(1, 6))
    assert lost == result.summary["network"]["packets_lost"]
    # sin2:0.15 latency + 20 ms jitter + (K + 1) / f: the hard bound of link.h (d1 hears d2
    # only, over the default laws; d2 hears d5 over its own 0.2 s latency).
    assert result.telemetry["d1_aoi"].max() <= 0.15 + 0.02 + 3 / 20 + 1e-12
    assert result.telemetry["d2_aoi"].max() > 0.2
    assert result.states.shape == (len(result.array), 5, 8)
    assert result.summary["network"]["link_laws"] == "d5->d2 latency=const:0.2"


def test_bad_network_raises_with_the_cli_message(pentagon):
    fleet = formation.load_fleet(pentagon)
    with pytest.raises(formation.InputError, match=r"^network\['loss'\]: P must be in \[0, 1\]"):
        fleet.simulate(duration=1, network={"broadcast_rate": 20, "loss": "bernoulli:2"})
    with pytest.raises(formation.InputError, match="unknown key 'rate'"):
        fleet.simulate(duration=1, network={"rate": 20})
    with pytest.raises(formation.InputError,
                       match=r"^network\['links'\]: entry 'd4->d2 loss=none': d2 does not"):
        fleet.simulate(duration=1, network={"broadcast_rate": 20, "links": "d4->d2 loss=none"})


def test_python_threads_give_the_serial_results(pentagon):
    fleet = formation.load_fleet(pentagon)
    delays = ["const:0.1", "const:0.2", "sin2:0.15", "none"]
    serial = [fleet.simulate(duration=2, delay=d).summary for d in delays]
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        threaded = list(pool.map(lambda d: fleet.simulate(duration=2, delay=d).summary, delays))
    assert threaded == serial


def test_analyze_is_analyze_json(pentagon, formation_cli, tmp_path):
    completed = run_cli(formation_cli, "analyze", "--model", pentagon, "--bounds",
                        "smallgain,exact", "--json", cwd=tmp_path)
    assert completed.returncode == 0, completed.stderr
    cli = json.loads(completed.stdout)
    ours = formation.analyze(model=pentagon, bounds=["smallgain", "exact"])
    # Exact: the same code on the same OpenBLAS kernel (the CLI inherits OPENBLAS_CORETYPE).
    for key in ("exact_margin_s", "smallgain_tmax_s", "spectral_abscissa", "status", "verdict"):
        assert ours[key] == cli[key]


def test_analyze_names_a_bad_bound_like_the_cli(pentagon, formation_cli, tmp_path):
    completed = run_cli(formation_cli, "analyze", "--model", pentagon, "--bounds", "nope",
                        cwd=tmp_path)
    assert completed.returncode == 2
    with pytest.raises(formation.InputError) as error:
        formation.analyze(model=pentagon, bounds="nope")
    cli_message = completed.stderr.strip().removeprefix("formation: ")
    assert cli_message.startswith("--bounds: ")
    assert str(error.value) == "bounds" + cli_message.removeprefix("--bounds")


def test_design_refuses_a_bad_flag_by_name(pentagon):
    with pytest.raises(formation.InputError, match="^min_decay: "):
        formation.design(model=pentagon, min_decay=-1)


def test_generate_writes_a_fleet_that_flies(tmp_path):
    out = tmp_path / "fleet" / "tri.xml"
    made = formation.generate(n=3, out=str(out), seed=4, target_speed=40)
    assert made["drones"] == ["d1", "d2", "d3"]
    assert formation.load_fleet(str(out)).simulate(duration=1).summary["drones"] == made["drones"]
    with pytest.raises(formation.InputError, match="^n: "):
        formation.generate(n=1, out=str(tmp_path / "one.xml"))


def test_plot_writes_the_figures(pentagon, formation_cli, tmp_path):
    completed = run_cli(formation_cli, "run", "--model", pentagon, "--duration", "2",
                        "--telemetry", str(tmp_path / "run.csv"), "--summary",
                        str(tmp_path / "summary.json"), cwd=tmp_path)
    assert completed.returncode == 0, completed.stderr
    figures = formation.plot(telemetry=str(tmp_path / "run.csv"), out_dir=str(tmp_path / "fig"))
    assert [f.split("/")[-1] for f in figures["figures"]] == [
        "trajectories.png", "speed.png", "heading.png", "formation_error.png", "delay.png",
        "separation.png"]


def test_help_shows_the_signatures():
    import inspect
    assert list(inspect.signature(formation.Fleet.simulate).parameters) == [
        "self", "duration", "gains", "delay", "network", "telemetry_rate", "safety_filter",
        "events"]
    assert "InputError" in formation.load_fleet.__doc__


def test_render_writes_the_video_beside_its_summary(pentagon, tmp_path):
    out = tmp_path / "video" / "f.mp4"
    made = formation.render(model=pentagon, duration=1, width=160, height=96, fps=10, out=str(out))
    assert made["status"] == 0 and not made["diverged"]
    assert out.stat().st_size > 0
    assert made["summary"]["drones"] == ["d1", "d2", "d3", "d4", "d5"]
    assert made["telemetry"] == str(tmp_path / "video" / "run.csv")
    # Its twin: an odd width is refused by name, before any flight or file.
    with pytest.raises(formation.InputError, match="^width/height: "):
        formation.render(model=pentagon, duration=1, width=161, out=str(tmp_path / "odd" / "f.mp4"))
    assert not (tmp_path / "odd").exists()


def test_render_takes_a_fleet_and_its_network(pentagon, tmp_path):
    fleet = formation.load_fleet(pentagon)
    network = {"broadcast_rate": 20, "loss": "bernoulli:0.2:2"}
    made = formation.render(model=fleet, duration=1, width=160, height=96, fps=10,
                            out=str(tmp_path / "f.mp4"), network=network)
    assert made["status"] == 0
    assert made["summary"]["model"] == fleet.source
    assert made["summary"]["network"]["loss"] == "bernoulli:0.2:2"
    assert made["summary"] == fleet.simulate(duration=1, network=network).summary
    # Its twin: a bad network law is refused by its keyword, before any file.
    with pytest.raises(formation.InputError, match=r"^network\['loss'\]: "):
        formation.render(model=fleet, duration=1, width=160, height=96, fps=10,
                         out=str(tmp_path / "bad" / "f.mp4"), network={"broadcast_rate": 20,
                                                                     "loss": "bernoulli:2"})
    assert not (tmp_path / "bad").exists()


def test_analyze_takes_a_fleet(pentagon):
    # The case: a Fleet from load_fleet where a model is expected.
    fleet = formation.load_fleet(pentagon)
    ours = formation.analyze(fleet, bounds="smallgain")
    assert ours == {**formation.analyze(pentagon, bounds="smallgain"), "seconds": ours["seconds"]}
    assert ours["model"] == fleet.source and ours["verdict"] == "certified_smallgain"
    # Its twin: something that is neither a Fleet nor a path is refused by its keyword.
    with pytest.raises(formation.InputError, match="^model: expected a fleet file's path or a "):
        formation.analyze(5)


def test_analyze_takes_the_scenario_keywords_of_simulate(pentagon, formation_cli, tmp_path):
    network = {"broadcast_rate": 50, "loss": "bernoulli:0.2:1", "jitter": "uniform:0:0.01",
               "links": "d5->d2 latency=const:0.05 loss=none"}
    completed = run_cli(formation_cli, "analyze", "--model", pentagon, "--bounds", "smallgain",
                        "--delay", "const:0.01", "--broadcast-rate", "50", "--loss",
                        "bernoulli:0.2:1", "--jitter", "uniform:0:0.01", "--links",
                        "d5->d2 latency=const:0.05 loss=none", "--json", cwd=tmp_path)
    assert completed.returncode == 0, completed.stderr
    cli = json.loads(completed.stdout)
    ours = formation.analyze(pentagon, bounds="smallgain", delay="const:0.01", network=network)
    for key in ("verdict", "delay", "gains", "smallgain_tmax_s"):
        assert ours[key] == cli[key]
    for key in ("worst_case_age_s", "certified_per_link_s", "certificate", "loss", "link_laws"):
        assert ours["network"][key] == cli["network"][key]
    assert ours["verdict"] == "certified_network"
    # The twin: a slower broadcast is another network, judged as such.
    slow = formation.analyze(pentagon, bounds="smallgain", delay="const:0.01",
                             network={**network, "broadcast_rate": 10})
    assert slow["network"]["worst_case_age_s"] > ours["network"]["worst_case_age_s"]
    assert slow["verdict"] == "not_certified"


@pytest.mark.parametrize("call, message", [
    (lambda fleet: fleet.simulate(duration=-1), "duration: expected seconds in (0, 86400]"),
    (lambda fleet: fleet.simulate(duration=1, telemetry_rate=7), "telemetry_rate: expected a rate"),
    (lambda fleet: fleet.simulate(duration="long"), "duration: expected a number, got 'long'"),
    (lambda fleet: fleet.simulate(duration=1, delay="sin2:x"), "delay 'sin2:x': expected a"),
    (lambda fleet: fleet.simulate(duration=1, network={"loss": "bernoulli:0.1"}),
     "network['loss']: needs packets: a network['broadcast_rate'] > 0"),
    (lambda fleet: formation.analyze(fleet, d=2), "d: expected 0 <= d < 1"),
    (lambda fleet: formation.analyze(fleet, network={"broadcast_rate": 300}),
     "network['broadcast_rate']: expected a rate whose period"),
    (lambda fleet: formation.analyze(system="x.json", delay="const:0.1"),
     "delay: does not apply with system"),
    (lambda fleet: formation.analyze("nowhere.xml"), "model 'nowhere.xml': no such fleet file"),
    (lambda fleet: formation.render(fleet, duration=0, out="x.mp4"), "duration: "),
    (lambda fleet: formation.render(fleet, fps="fast", out="x.mp4"), "Could not convert: fps = fast"),
    (lambda fleet: formation.load_fleet("nowhere.xml"), "path 'nowhere.xml': no such fleet file"),
])
def test_errors_name_the_python_keyword(call, message, pentagon):
    with pytest.raises(formation.InputError) as error:
        call(formation.load_fleet(pentagon))
    assert str(error.value).startswith(message), str(error.value)
    assert "--" not in str(error.value), str(error.value)


def test_the_same_keywords_with_good_values_pass(pentagon, tmp_path):
    # The twin of the renaming: the keywords above, each with a value that is right.
    fleet = formation.load_fleet(pentagon)
    assert not fleet.simulate(duration=1, telemetry_rate=10, delay="sin2:0.1",
                              network={"broadcast_rate": 20, "loss": "bernoulli:0.1"}).diverged
    assert formation.analyze(fleet, d=0.5, bounds="smallgain")["d"] == 0.5
    assert formation.render(fleet, duration=1, fps=10, width=160, height=96,
                            out=str(tmp_path / "x.mp4"))["status"] == 0


def test_safety_filter_keyword_flies_the_filter_and_names_itself():
    fleet = formation.load_fleet("models/hexagon6.xml")
    off = fleet.simulate(duration=5, safety_filter=False)
    on = fleet.simulate(duration=5)  # the file says on
    assert off.summary["safety"]["collisions"] >= 1 and not off.summary["safety"]["filter"]["on"]
    assert on.summary["safety"]["collisions"] == 0 and on.summary["safety"]["filter"]["on"]
    assert on.telemetry["min_clearance"].min() >= on.summary["safety"]["closest_pass"]["clearance_m"]
    with pytest.raises(formation.InputError, match="^safety_filter: expected on or off, got 'maybe'"):
        fleet.simulate(duration=1, safety_filter="maybe")
