"""formation: delay-robust formation control of drones in MuJoCo, from Python.

A thin layer over the C++ library that build/formation runs (formation._formation): the same
flights, numbers and error messages as the CLI.

    import formation
    fleet = formation.load_fleet("models/pentagon5.xml")
    result = fleet.simulate(duration=20, delay="const:0.2")
    result.summary["final"]["formation_error_m"], result.telemetry  # dict, pandas DataFrame
    formation.analyze(model="models/pentagon5.xml", bounds="exact")  # dict, as analyze --json
    formation.sweep({"duration": 5}, {"gain_scale": [0.5, 1, 2]})  # DataFrame, one row per case

Import it with PYTHONPATH=build/python (after the README's build). Bad input raises
formation.InputError with the CLI's message (what exits 2 there); a diverged flight is a result
(summary["diverged"]), not an exception. The C++ work runs with the GIL released, so Python threads
fly in parallel.
"""

import math as _math
import numbers as _numbers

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


def _gains_text(gains, flag="--gains"):
    """None -> "" (the model's); "k1,k2,k3,k4" as is; a sequence of four numbers joined."""
    if gains is None:
        return ""
    if isinstance(gains, str):
        return gains
    try:
        return ",".join(_number_text(k) for k in gains)
    except TypeError:
        raise InputError(f"{flag}: expected 'k1,k2,k3,k4' or four numbers, got {gains!r}") from None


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
    return _formation._load_fleet(str(path))


class SimulationResult:
    """One flight: its summary (the keys of summary.json) and its telemetry.

    summary:     dict, exactly what `formation run` writes to summary.json
    diverged:    summary["diverged"] (a diverged flight is a result, not an exception)
    columns:     the telemetry CSV's columns: t, tau, then N_x, N_y, N_theta, N_v, N_omega, N_F,
                 N_torque, N_thrust_rate per drone N (SI units, theta in rad), then over packets
                 N_aoi, N_lost per drone N (largest age of information over N's in-links [s],
                 packets lost on them so far)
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


def simulate(self, duration=60.0, gains=None, delay=None, network=None, telemetry_rate=100.0):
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

    The same flags give the same numbers as `formation run`. Raises InputError with the CLI's
    message (e.g. "--gains: ..."). The GIL is released while MuJoCo runs.
    """
    network = dict(network or {})
    unknown = sorted(set(network) - {"broadcast_rate", "loss", "jitter", "links"})
    if unknown:
        raise InputError(f"network: unknown key '{unknown[0]}'; expected broadcast_rate, loss, "
                         "jitter, links")
    raw = _formation._simulate(
        self,
        float(duration),
        _gains_text(gains),
        "" if delay is None else str(delay),
        float(telemetry_rate),
        float(network.get("broadcast_rate", -1.0)),
        str(network.get("loss", "")),
        str(network.get("jitter", "")),
        str(network.get("links", "")),
    )
    return SimulationResult(raw)


Fleet.simulate = simulate
simulate.__qualname__ = "Fleet.simulate"
del simulate


def analyze(model="models/pentagon5.xml", gains=None, d=None, system=None, bounds=None):
    """Delay margins of a fleet's closed loop (formation analyze --json) -> dict.

    model:   fleet file (--model); gains: "k1,k2,k3,k4" or four numbers (--gains);
    d:       bound on the delay's rate, 0 <= d < 1 (--d; default the model's);
    system:  a JSON file {"A", "B"} to analyse instead of a fleet (--system);
    bounds:  "theorem1,theorem2,wirtinger,smallgain,exact" or a list of them (--bounds; default
             all, the LMIs only up to 20 states).
    The dict is what `analyze --json` prints (T_max in s, the verdict). Raises InputError.
    """
    if isinstance(bounds, (list, tuple)):
        bounds = ",".join(bounds)
    return _formation._analyze(
        str(model),
        _gains_text(gains),
        None if d is None else float(d),
        "" if system is None else str(system),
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
    InputError naming the flag.
    """
    request = _formation._DesignRequest()
    request.model = str(model)
    request.d = "" if d is None else _number_text(d)
    request.min_decay = _number_text(min_decay)
    if isinstance(gain_bounds, (list, tuple)):
        gain_bounds = ":".join(_number_text(v) for v in gain_bounds)
    request.gain_bounds = str(gain_bounds)
    request.starts = _number_text(starts)
    request.seed = _number_text(seed)
    request.start_gains = _gains_text(start_gains, "--start-gains")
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
    naming the flag.
    """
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
):
    """Flies a fleet and renders an H.264 MP4 (formation render) -> dict {"out", "telemetry",
    "summary" (the summary.json as a dict), "diverged", "status" (the CLI's: 0, or 3 when the
    flight diverged: the video shows what was flown)}. Keywords are render's flags; telemetry and
    summary default to run.csv and summary.json beside out. Raises InputError.
    """
    import json
    import os

    folder = os.path.dirname(str(out))
    telemetry = telemetry or os.path.join(folder, "run.csv")
    summary = summary or os.path.join(folder, "summary.json")
    status = _run_cli(
        _flag_args(
            "render",
            model=model,
            duration=duration,
            gains=_gains_text(gains) or None,
            delay=delay,
            out=out,
            fps=fps,
            width=width,
            height=height,
            telemetry=telemetry,
            summary=summary,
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
    out_dir: folder for trajectories, speed, heading, formation_error and delay .png, and
    age_of_information.png when the telemetry is of a fleet over packets.
    """
    return {"figures": _formation._plot(str(telemetry), "" if summary is None else str(summary), str(out_dir))}


from formation._sweep import sweep  # noqa: E402  (uses the names above)
