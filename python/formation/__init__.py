"""formation: delay-robust formation control of drones in MuJoCo, from Python.

A thin layer over the C++ library that build/formation runs (formation._formation): the same
flights, numbers and error messages as the CLI.

    import formation
    fleet = formation.load_fleet("models/pentagon5.xml")
    result = fleet.simulate(duration=20, delay="const:0.2")
    result.summary["final"]["formation_error_m"], result.telemetry  # dict, pandas DataFrame
    formation.analyze(model="models/pentagon5.xml", bounds="exact")  # dict, as analyze --json
    formation.sweep({"duration": 5}, {"gain_scale": [0.5, 1, 2]})  # DataFrame, one row per case

Import it with PYTHONPATH=build/python (after the README's build). Wherever a fleet is expected,
a Fleet from load_fleet or a path to its file will do. Bad input raises formation.InputError with
the CLI's message (what exits 2 there), naming the keyword you wrote instead of the CLI's flag
("duration: ..." where the CLI says "--duration: ..."); a diverged flight is a result
(summary["diverged"]), not an exception. The C++ work runs with the GIL released, so Python threads
fly in parallel.
"""

import math as _math
import numbers as _numbers
import os as _os
import re as _re

from formation import _formation
from formation._formation import Fleet, InputError

__all__ = [
    "Fleet",
    "InputError",
    "SimulationResult",
    "analyze",
    "design",
    "generate",
    "load_fleet",
    "plot",
    "render",
    "sweep",
]


def _number_text(value):
    """A number as text that reads back as the same double (Python's repr is shortest round-trip)."""
    if isinstance(value, bool):
        raise InputError(f"expected a number, got {value!r}")
    if isinstance(value, _numbers.Integral):
        return str(int(value))
    if isinstance(value, _numbers.Real):
        return repr(float(value))
    return str(value)


def _gains_text(gains, keyword="gains"):
    """None -> "" (the model's); "k1,k2,k3,k4" as is; a sequence of four numbers joined."""
    if gains is None:
        return ""
    if isinstance(gains, str):
        return gains
    try:
        return ",".join(_number_text(k) for k in gains)
    except TypeError:
        raise InputError(f"{keyword}: expected 'k1,k2,k3,k4' or four numbers, got {gains!r}") from None


def _float(value, keyword):
    """float(value), or an InputError naming the keyword."""
    try:
        if isinstance(value, bool):
            raise TypeError
        return float(value)
    except (TypeError, ValueError):
        raise InputError(f"{keyword}: expected a number, got {value!r}") from None


_NETWORK_KEYS = ("broadcast_rate", "loss", "jitter", "links")
_FLAG = _re.compile(r"(?<![\w-])--[a-z][a-z0-9-]*")


class _Keywords:
    """Errors raised from Python name the keyword the caller wrote, not the CLI's flag.

    The library's InputError messages name flags ("--duration: expected ..."); in a `with
    _Keywords("formation.render", "duration", ...)` block each keyword's flag (dashes for
    underscores) becomes the keyword ("duration: expected ..."), network's --loss becomes
    network['loss'], and --help becomes help(formation.render). `flags` adds other renames.
    """

    def __init__(self, function, *keywords, flags=None):
        self._names = {"--" + k.replace("_", "-"): k for k in keywords}
        if "network" in keywords:
            self._names.update({"--" + k.replace("_", "-"): f"network[{k!r}]" for k in _NETWORK_KEYS})
        self._names.update(flags or {})
        self._names["--help"] = f"help({function})"

    def rename(self, message):
        return _FLAG.sub(lambda flag: self._names.get(flag.group(0), flag.group(0)), message)

    def __enter__(self):
        return self

    def __exit__(self, kind, error, traceback):
        if kind is None or not issubclass(kind, InputError):
            return False
        renamed = self.rename(str(error))
        if renamed == str(error):
            return False
        raise InputError(renamed) from None


def _model_path(model, keyword="model"):
    """A fleet file's path: a Fleet stands for the file it was loaded from (Fleet.source)."""
    if isinstance(model, Fleet):
        return model.source
    try:
        return _os.fspath(model)
    except TypeError:
        raise InputError(f"{keyword}: expected a fleet file's path or a formation.Fleet, got "
                         f"{model!r}") from None


def _network_fields(network):
    """The network keyword's dict, checked: {key: value} of broadcast_rate, loss, jitter, links."""
    if network is None:
        return {}
    if not isinstance(network, dict):
        raise InputError(f"network: expected a dict with any of {', '.join(_NETWORK_KEYS)}, got "
                         f"{network!r}")
    unknown = sorted(set(network) - set(_NETWORK_KEYS))
    if unknown:
        raise InputError(f"network: unknown key '{unknown[0]}'; expected broadcast_rate, loss, "
                         "jitter, links")
    return dict(network)


def _switch_text(value):
    """None -> "" (the model's), True/False -> "on"/"off", text as given (checked by C++)."""
    if value is None:
        return ""
    if isinstance(value, bool):
        return "on" if value else "off"
    return str(value)


def _scenario(model="models/pentagon5.xml", gains=None, delay=None, network=None,
              safety_filter=None, events=None):
    """The keywords as the C++ Scenario (src/scenario.h) that the CLI's flags fill."""
    scenario = _formation._Scenario()
    scenario.model = _model_path(model)
    scenario.gains = _gains_text(gains)
    scenario.delay = "" if delay is None else str(delay)
    fields = _network_fields(network)
    if "broadcast_rate" in fields:
        scenario.broadcast_rate = _float(fields["broadcast_rate"], "network['broadcast_rate']")
    for key in ("loss", "jitter", "links"):
        if key in fields:
            setattr(scenario, key, str(fields[key]))
    scenario.safety_filter = _switch_text(safety_filter)
    if events is not None:
        scenario.events = str(events) if str(events) else "none"
    return scenario


def _flag_args(command, **flags):
    """`command --flag value ...` for the CLI: names as the flags (underscores -> dashes), None
    omitted, True a bare flag, False omitted, sequences comma-joined."""
    args = [command]
    for name, value in flags.items():
        if value is None or value is False:
            continue
        flag = "--" + name.replace("_", "-")
        if value is True:
            args.append(flag)
        elif isinstance(value, (list, tuple)):
            args += [flag, ",".join(_number_text(v) for v in value)]
        else:
            args += [flag, _number_text(value)]
    return args


def load_fleet(path="models/pentagon5.xml"):
    """Loads and checks a fleet file (models/README.md) -> Fleet.

    path: an MJCF fleet file; a shipped fleet's name ("models/ring20.xml" or "ring20.xml") is
    found from any folder, as --model does. Raises InputError naming the file and field.

    The Fleet has the file's formation: drones (names), masses [kg], yaw_inertias [kg m^2],
    neighbours ({drone: [drones it hears]}), informed, offsets (n x 2, [m]), target_velocity
    [m/s], gains (k1..k4), delay (the law), delay_rate_bound (d), sideslip_damping [N s/m],
    min_speed [m/s], divergence_error [m], divergence_velocity_error [m/s]. The network fields
    (formation/broadcast_rate, loss, jitter) are overridden per flight by simulate(network=...).
    """
    with _Keywords("formation.load_fleet", flags={"--model": "path"}):
        return _formation._load_fleet(_os.fspath(path))


class SimulationResult:
    """One flight: its summary (the keys of summary.json) and its telemetry.

    summary:     dict, exactly what `formation run` writes to summary.json
    diverged:    summary["diverged"] (a diverged flight is a result, not an exception)
    columns:     the telemetry CSV's columns: t, tau, then N_x, N_y, N_theta, N_v, N_omega, N_F,
                 N_torque, N_thrust_rate per drone N (SI units, theta in rad), then over packets
                 N_aoi, N_lost per drone N (largest age of information over N's in-links [s],
                 packets lost on them so far), then min_clearance (the smallest
                 |xi_i - xi_j| - r_i - r_j over the pairs [m]; negative: a collision)
    array:       float64 numpy array, one row per sample, in `columns` order
    t, tau:      1-D arrays [s]
    states:      float64 array (samples, drones, 8): x, y, theta, v, omega, F, torque,
                 thrust_rate
    telemetry:   the same as a pandas DataFrame with the CSV's columns
    """

    def __init__(self, raw):
        self.summary = raw.summary
        self.drone_names = list(raw.drone_names)
        self.columns = list(raw.columns)
        self.array = raw.array()
        self._frame = None

    @property
    def diverged(self):
        return bool(self.summary["diverged"])

    @property
    def t(self):
        return self.array[:, 0]

    @property
    def tau(self):
        return self.array[:, 1]

    @property
    def states(self):
        n = len(self.drone_names)
        return self.array[:, 2 : 2 + 8 * n].reshape(len(self.array), n, 8)

    @property
    def telemetry(self):
        if self._frame is None:
            import pandas

            self._frame = pandas.DataFrame(self.array, columns=self.columns)
        return self._frame

    def __repr__(self):
        final = self.summary["final"]
        return (
            f"<formation.SimulationResult t = {self.summary['end_time_s']:.1f} s, "
            f"formation error {final['formation_error_m']} m, diverged {self.diverged}>"
        )


def simulate(self, duration=60.0, gains=None, delay=None, network=None, telemetry_rate=100.0,
             safety_filter=None, events=None):
    """Flies the fleet in MuJoCo -> SimulationResult (formation run, in memory).

    duration:        simulated seconds (--duration)
    gains:           "k1,k2,k3,k4" or four numbers; None: the model's (--gains)
    delay:           a delay law, "none" | "const:T" | "sin2:PEAK[:RATE]" |
                     "random:PEAK:RATE:SEED"; None: the model's (--delay)
    network:         None: the model's network fields; else a dict overriding them, with
                     the keys of the CLI's flags: broadcast_rate [Hz] (--broadcast-rate; 0 reads
                     continuously), loss ("bernoulli:P[:K]", "gilbert:PGB:PBG:LG:LB[:K]",
                     --loss), jitter ("uniform:LO:HI", "shexp:SHIFT:MEAN:CAP", --jitter) and
                     links (per-link laws "FROM->TO latency=LAW loss=LAW jitter=LAW; ...",
                     --links)
    telemetry_rate:  telemetry rows per second (--telemetry-rate)
    safety_filter:   True/"on" or False/"off": the barrier filter that keeps the drones apart
                     (docs/safety.md); None: the model's formation/safety_filter
                     (--safety-filter). The summary's "safety" object and the telemetry's
                     min_clearance column measure separation either way.
    events:          an event schedule "TIME fail NAME; TIME join NAME; TIME link_down
                     FROM->TO [S [every P]]; ..." (docs/events.md) replacing the model's
                     formation/events; "" or "none": no events; None: the model's (--events).
                     The summary's "events" list each change and its re-form time; the
                     telemetry gains a <drone>_status column (0 active, 1 failed, 2 reserve).

    The same flags give the same numbers as `formation run`. Raises InputError with the CLI's
    message, naming the keyword (e.g. "gains: ...", "network['loss']: ..."). The GIL is released
    while MuJoCo runs.
    """
    with _Keywords("formation.Fleet.simulate", "duration", "gains", "delay", "network",
                   "telemetry_rate", "safety_filter", "events"):
        scenario = _scenario(self.source, gains, delay, network, safety_filter, events)
        raw = _formation._simulate(self, scenario, _float(duration, "duration"),
                                   _float(telemetry_rate, "telemetry_rate"))
    return SimulationResult(raw)


Fleet.simulate = simulate
simulate.__qualname__ = "Fleet.simulate"
del simulate


def analyze(model="models/pentagon5.xml", gains=None, d=None, system=None, bounds=None, delay=None,
            network=None):
    """Delay margins of a fleet's closed loop (formation analyze --json) -> dict.

    model:   a Fleet or a fleet file (--model); gains: "k1,k2,k3,k4" or four numbers (--gains);
    d:       bound on the delay's rate, 0 <= d < 1 (--d; default the model's);
    system:  a JSON file {"A", "B"} to analyse instead of a fleet (--system);
    bounds:  "theorem1,theorem2,wirtinger,smallgain,exact" or a list of them (--bounds; default
             all, the LMIs only up to 20 states);
    delay, network: the scenario judged, as simulate takes them (--delay; network's keys
             broadcast_rate, loss, jitter, links are --broadcast-rate, --loss, --jitter, --links):
             the verdict is for this delay law and this network (the fleet's with these
             overrides).
    The dict is what `analyze --json` prints (T_max in s, the verdict). Raises InputError naming
    the keyword.
    """
    if isinstance(bounds, (list, tuple)):
        bounds = ",".join(bounds)
    with _Keywords("formation.analyze", "model", "gains", "d", "system", "bounds", "delay",
                   "network"):
        scenario = _scenario(model, gains, delay, network)
        return _formation._analyze(
            scenario,
            model if isinstance(model, Fleet) else None,
            None if d is None else _float(d, "d"),
            "" if system is None else _os.fspath(system),
            bounds,
        )


def design(
    model="models/pentagon5.xml",
    d=None,
    min_decay=0.15,
    gain_bounds="0.05:20",
    starts=4,
    seed=1,
    start_gains=None,
    max_iterations=300,
    time_limit=1200,
    bound="auto",
    limited_memory=False,
    verbose=False,
    write_model=None,
):
    """Gains maximising the certified delay bound at a required decay rate (formation design
    --json) -> dict, plus "designed": True when certified (the CLI's exit 0; else exit 4).

    Keywords are design's flags (dashes as underscores): d, min_decay [1/s], gain_bounds
    ("LO:HI" or (LO, HI)), starts, seed, start_gains, max_iterations, time_limit [s], bound
    (theorem1 | smallgain | auto), limited_memory, verbose, write_model (a path). Raises
    InputError naming the keyword. model: a Fleet or a fleet file.
    """
    with _Keywords("formation.design", "model", "d", "min_decay", "gain_bounds", "starts", "seed",
                   "start_gains", "max_iterations", "time_limit", "bound", "limited_memory",
                   "verbose", "write_model"):
        return _design(model, d, min_decay, gain_bounds, starts, seed, start_gains,
                       max_iterations, time_limit, bound, limited_memory, verbose, write_model)


def _design(model, d, min_decay, gain_bounds, starts, seed, start_gains, max_iterations,
            time_limit, bound, limited_memory, verbose, write_model):
    request = _formation._DesignRequest()
    request.model = _model_path(model)
    request.d = "" if d is None else _number_text(d)
    request.min_decay = _number_text(min_decay)
    if isinstance(gain_bounds, (list, tuple)):
        gain_bounds = ":".join(_number_text(v) for v in gain_bounds)
    request.gain_bounds = str(gain_bounds)
    request.starts = _number_text(starts)
    request.seed = _number_text(seed)
    request.start_gains = _gains_text(start_gains, "start_gains")
    request.max_iterations = _number_text(max_iterations)
    request.time_limit = _number_text(time_limit)
    request.bound = str(bound)
    request.limited_memory = bool(limited_memory)
    request.verbose = bool(verbose)
    request.write_model = "" if write_model is None else str(write_model)
    return _formation._design(request)


def _run_cli(args):
    """Runs `formation ARGS` in this process; returns its exit status (InputError for exit 2)."""
    return _formation._cli([str(a) for a in args])


def generate(n, out, **flags):
    """Writes a fleet file (formation generate) -> dict {"out", "name", "drones", "status"}.

    n, out: --n and --out. Other keywords are generate's flags, dashes as underscores: shape,
    radius, topology, chords, informed (e.g. [1, 3]), seed, start ((x, y)), spread,
    target_speed, target_heading, gains, delay, delay_rate_bound, name. Raises InputError
    naming the keyword.
    """
    with _Keywords("formation.generate", "n", "out", *flags):
        if "gains" in flags and not isinstance(flags["gains"], str) and flags["gains"] is not None:
            flags["gains"] = _gains_text(flags["gains"])
        status = _run_cli(_flag_args("generate", n=n, out=out, **flags))
        fleet = load_fleet(out)
    return {"out": str(out), "name": fleet.name, "drones": fleet.drones, "status": status}


def render(
    model="models/pentagon5.xml",
    duration=60.0,
    gains=None,
    delay=None,
    out="out/formation.mp4",
    fps=30,
    width=1280,
    height=720,
    telemetry=None,
    summary=None,
    network=None,
):
    """Flies a fleet and renders an H.264 MP4 (formation render) -> dict {"out", "telemetry",
    "summary" (the summary.json as a dict), "diverged", "status" (the CLI's: 0, or 3 when the
    flight diverged: the video shows what was flown)}. Keywords are render's flags; model is a
    Fleet or a fleet file; network overrides the fleet's network as in simulate; telemetry and
    summary default to run.csv and summary.json beside out. Raises InputError naming the keyword.
    """
    import json

    with _Keywords("formation.render", "model", "duration", "gains", "delay", "out", "fps",
                   "width", "height", "telemetry", "summary", "network"):
        folder = _os.path.dirname(_os.fspath(out))
        telemetry = telemetry or _os.path.join(folder, "run.csv")
        summary = summary or _os.path.join(folder, "summary.json")
        status = _run_cli(
            _flag_args(
                "render",
                model=_model_path(model),
                duration=duration,
                gains=_gains_text(gains) or None,
                delay=delay,
                out=out,
                fps=fps,
                width=width,
                height=height,
                telemetry=telemetry,
                summary=summary,
                **_network_fields(network),
            )
        )
    with open(summary) as f:
        summary_dict = json.load(f)
    return {
        "out": str(out),
        "telemetry": telemetry,
        "summary": summary_dict,
        "diverged": bool(summary_dict["diverged"]),
        "status": status,
    }


def plot(telemetry="out/run.csv", summary=None, out_dir="out/figures"):
    """The paper's figures of a recorded run (formation plot) -> dict {"figures": [PNG paths]}.

    telemetry: the run's CSV; summary: its summary.json (default beside the telemetry);
    out_dir: folder for trajectories, speed, heading, formation_error and delay .png,
    age_of_information.png when the telemetry is of a fleet over packets, and separation.png
    when it has the min_clearance column (every run's since docs/safety.md).
    """
    with _Keywords("formation.plot", "telemetry", "summary", "out_dir"):
        return {"figures": _formation._plot(str(telemetry), "" if summary is None else str(summary),
                                            str(out_dir))}


from formation._sweep import sweep  # noqa: E402  (uses the names above)
