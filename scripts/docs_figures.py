#!/usr/bin/python3
"""Regenerates (or checks) every figure the docs quote from the tool.

A quoted figure lives in a marked block of a Markdown file:

    <!-- docs_figures: NAME -->
    ...text printed by a command...
    <!-- /docs_figures -->

FIGURES below is the one place that says which command fills which block. Run

    scripts/docs_figures.py            rewrite every block from the commands
    scripts/docs_figures.py --check    fail, with a diff, where a committed block differs

from anywhere; commands run in the repository root with build/formation (or --build DIR).
Both skip the parts marked slow (the large fleets' rows, the stability map), keeping their
committed text, unless --all is given; --figures NAMES limits either to some blocks
(`--all --figures fleet-table` recomputes every fleet's row, swarm500's included: about 13 CPU-minutes).
To quote a new figure: add a block to the doc and one Figure(...) line here; `ctest -R
docs_figures` then keeps it true.

What "the same" means: the text between numbers must match exactly, and each number must be
within a relative tolerance of RELATIVE_TOLERANCE (1e-9) of the committed one, or within
ABSOLUTE_FLOOR (1e-14) for values near 0 (LAPACK's zero is a few 1e-16). A number is a decimal
standing alone, optionally signed: -0.1520, 36.76, 1e-9, 0.05108827932357228; digits inside a
word (pentagon5, d3, k1, ring20.xml, sin2) or a dotted run (2.2.2) are text. Why: OpenBLAS picks
its kernels by CPU (OPENBLAS_CORETYPE), so a 17-digit eigenvalue from LAPACK changes in its last
bits from one machine to the next; a change a reader can see, in a table's 4 digits or
in the first 9 digits of a JSON number, still fails. The rewrite mode keeps a committed block
that matches within the tolerance, so the docs do not churn from machine to machine.
"""

import argparse
import contextlib
import dataclasses
import difflib
import io
import json
import os
import re
import shlex
import subprocess
import sys
import tempfile
from typing import Callable, List, Optional

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
BEGIN = re.compile(r"^<!-- docs_figures: (\S+) -->\n", re.M)
END = "<!-- /docs_figures -->"

# Numbers in a block are compared within these (the docstring says why); the rest exactly.
RELATIVE_TOLERANCE = 1e-9
ABSOLUTE_FLOOR = 1e-14
# A decimal not joined to a word or a dot on either side: pentagon5, d3, 2.2.2 stay text.
NUMBER = re.compile(r"(?<![\w.])[-+]?(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][-+]?\d+)?(?![\w.])")


def split_numbers(text: str):
    """(the text with each number replaced by a marker, the numbers as floats)."""
    numbers = [float(m.group()) for m in NUMBER.finditer(text)]
    return NUMBER.sub("\0", text), numbers


def close(a: float, b: float) -> bool:
    return abs(a - b) <= max(RELATIVE_TOLERANCE * max(abs(a), abs(b)), ABSOLUTE_FLOOR)


def difference(committed: str, made: str) -> str:
    """What makes two blocks different figures, in one line."""
    committed_text, committed_numbers = split_numbers(committed)
    made_text, made_numbers = split_numbers(made)
    if committed_text != made_text:
        return "the text differs (numbers aside)"
    a, b = next((a, b) for a, b in zip(committed_numbers, made_numbers) if not close(a, b))
    return (f"{a!r} (committed) vs {b!r} (from the tool): beyond the relative tolerance "
            f"{RELATIVE_TOLERANCE:g}")


def same_figure(committed: str, made: str) -> bool:
    """Whether two blocks are the same figure: equal text, numbers within the tolerance."""
    if committed == made:
        return True
    committed_text, committed_numbers = split_numbers(committed)
    made_text, made_numbers = split_numbers(made)
    return committed_text == made_text and all(
        close(a, b) for a, b in zip(committed_numbers, made_numbers))


class Tool:
    """build/formation, run in the repository root."""

    def __init__(self, build: str):
        self.binary = os.path.join(build, "formation")

    def run(self, args: str, ok=(0,), wrap=()) -> str:
        """Its output (stdout and stderr); {tmp} in args is a scratch folder for outputs; `wrap`
        runs it under another command (/usr/bin/time)."""
        with tempfile.TemporaryDirectory() as tmp:
            result = subprocess.run(list(wrap) + [self.binary] +
                                    shlex.split(args.replace("{tmp}", tmp)),
                                    cwd=ROOT, text=True, stdout=subprocess.PIPE,
                                    stderr=subprocess.STDOUT, check=False)
        if result.returncode not in ok:
            sys.exit(f"docs_figures: 'build/formation {args}' exited {result.returncode}:\n"
                     f"{result.stdout}")
        return result.stdout


def drop_seconds(text: str) -> str:
    """Wall times vary from run to run: '(10 SDPs, 0.58 s)' is quoted as '(10 SDPs)', and
    '(scaling full, 3 Hamiltonian tests, 0.84 s)' as '(scaling full, 3 Hamiltonian tests)'."""
    return re.sub(r"(\((?:\d+ SDPs?|scaling \w+, \d+ Hamiltonian tests?)), [0-9.]+ s\)", r"\1)",
                  text)


# Runs write their outputs to a scratch folder, not into the repository.
RUN_OUTPUTS = " --telemetry {tmp}/run.csv --summary {tmp}/summary.json"


def shell(args: str, filters=(drop_seconds,), ok=(0,), indent="", tail=None, shown=None):
    """A command and what it prints, as a terminal shows it; `shown` is the command line quoted
    (default: args without RUN_OUTPUTS)."""

    def make(tool: Tool) -> str:
        out = tool.run(args, ok=ok)
        for f in filters:
            out = f(out)
        lines = out.rstrip("\n").split("\n")
        if tail is not None:
            lines = lines[-tail:]
        text = [f"$ {shown or 'build/formation ' + args.replace(RUN_OUTPUTS, '')}"] + lines
        return "".join(indent + line + "\n" for line in text)

    return make


def fenced(make):
    return lambda tool: "```\n" + make(tool) + "```\n"


def model_fields(path: str) -> dict:
    """formation/gains, delay, delay_rate_bound of a fleet file, as written in it."""
    text = open(os.path.join(ROOT, path)).read()
    fields = {}
    for kind, name, data in re.findall(
            r'<(text|numeric) name="formation/(\w+)"[^>]*?data="([^"]*)"', text):
        fields[name] = data
    return fields


@dataclasses.dataclass
class FleetRow:
    file: str
    slow: bool = False  # analyze takes minutes: --check keeps the committed row


# analyze skips the LMIs past 20 states (ring20, swarm100, swarm500: "not computed"); swarm100's
# exact margin and small-gain certificate take a CPU-minute and swarm500's about 13, so their rows
# are kept unless --all.
FLEETS = [FleetRow("pentagon5.xml"), FleetRow("hexagon6.xml"), FleetRow("ring20.xml"),
          FleetRow("swarm100.xml", slow=True), FleetRow("swarm500.xml", slow=True),
          FleetRow("line4.xml"), FleetRow("pentagon5_lossy.xml")]
FLEET_HEADER = (
    "| file | gains k1 k2 k3 k4 | delay law | d | delay-free abscissa | "
    "exact constant-delay margin | certified T_max (Theorem 1 at d / Theorem 2 / small-gain) |\n"
    "|---|---|---|---|---|---|---|\n")


def seconds(value: Optional[float]) -> str:
    """Three significant digits: the fleets' margins run from 0.06 s to 0.4 s."""
    return "not computed" if value is None else f"{value:#.3g} s"


def fleet_row(tool: Tool, row: FleetRow) -> str:
    path = "models/" + row.file
    report = json.loads(tool.run(f"analyze --json --model {path}"))
    fields = model_fields(path)
    gains = " ".join(f"{k:.4g}" for k in report["gains"])
    d = fields.get("delay_rate_bound", "0.5")
    if "network" in report:
        # Over packets every link has its own age, so the bounds of one shared delay do not
        # apply (models/README.md): the per-link certificate and the worst-case age do.
        network = report["network"]
        age = network["worst_case_age_s"]
        bounds = (f"over packets: T_link {seconds(network['certified_per_link_s'])} per link, "
                  f"worst-case age {'unbounded' if age is None else seconds(age)}")
    else:
        bounds = (f"{seconds(report['theorem1_tmax_s'])} / {seconds(report['theorem2_tmax_s'])} / "
                  f"{seconds(report['smallgain_tmax_s'])}")
    return (f"| `{row.file}` | {gains} | `{report['delay']}` | {d} | "
            f"{report['spectral_abscissa']:.3f} | {seconds(report['exact_margin_s'])} | "
            f"{bounds} |\n")


def table_rows(tool: Tool, committed: str, all_rows: bool, fleets, make) -> str:
    """Each fleet's rows from make(tool, row), or for a slow fleet without --all its committed
    rows (those whose first cell is its `file`)."""
    kept = {}
    for line in committed.split("\n"):
        m = re.match(r"\| `([\w.]+)` \|", line)
        if m:
            kept[m.group(1)] = kept.get(m.group(1), "") + line + "\n"
    rows = []
    for row in fleets:
        if row.slow and not all_rows:
            if row.file not in kept:
                sys.exit(f"docs_figures: no committed row for {row.file}; run with --all")
            rows.append(kept[row.file])
        else:
            rows.append(make(tool, row))
    return "".join(rows)


def fleet_table(tool: Tool, committed: str, all_rows: bool) -> str:
    return FLEET_HEADER + table_rows(tool, committed, all_rows, FLEETS, fleet_row)


RING_SIZES = [10, 20, 30, 40, 60]
# The radius keeps the slots their safety distance apart (the analysis never reads positions).
RING_GENERATE = ("generate --n {n} --radius {radius} --topology ring --informed 1 "
                 "--gains 2.5,10,5.9,10 --out {tmp}/ring{n}.xml")


def long_rings(tool: Tool) -> str:
    """docs/small_gain.md: directed rings of ring20's gains lose delay-free stability."""
    rows = ""
    for n in RING_SIZES:
        with tempfile.TemporaryDirectory() as tmp:
            tool.run(RING_GENERATE.format(n=n, radius=2 * n, tmp=tmp))
            report = json.loads(tool.run(f"analyze --model {tmp}/ring{n}.xml --bounds exact --json"))
        a = report["spectral_abscissa"]
        rows += f"| {n} | {a:+.4f}{' (unstable)' if a > 0 and not rows.count('unstable') else ''} |\n"
    return "| drones | delay-free spectral abscissa |\n|---|---|\n" + rows


# docs/network.md: the lowest broadcast rate at which the pentagon still forms (10 ms latency,
# no jitter), without loss and with bernoulli:0.2:2, its self terms local (pentagon5_lossy.xml)
# and delayed (the same file with formation/self_terms delayed), beside the rate that the
# per-channel certificate guarantees.
NETWORK_RATES = [20, 10, 5, 4, 2.5, 2, 1.25]
NETWORK_LOSSES = ["none", "bernoulli:0.2:2"]


def network_rates(tool: Tool) -> str:
    lossy = open(os.path.join(ROOT, "models/pentagon5_lossy.xml")).read()
    with tempfile.TemporaryDirectory() as tmp:
        # The include (drone.xml) resolves beside the model: both go to the scratch folder.
        open(f"{tmp}/drone.xml", "w").write(open(os.path.join(ROOT, "models/drone.xml")).read())
        models = {"local": f"{tmp}/local.xml", "delayed": f"{tmp}/delayed.xml"}
        open(models["local"], "w").write(lossy)
        open(models["delayed"], "w").write(lossy.replace(
            '<text name="formation/self_terms" data="local"/>',
            '<text name="formation/self_terms" data="delayed"/>'))

        def flight(args: str) -> str:
            tool.run(f"{args} --telemetry {tmp}/r.csv --summary {tmp}/r.json", ok=(0, 3))
            s = json.load(open(f"{tmp}/r.json"))
            if s["diverged"]:
                return f"diverged at {s['end_time_s']:.1f} s"
            error, settle = s["final"]["formation_error_m"], s["settle_time_s"]
            return (f"settled at {settle:.2f} s, {error:.3g} m" if settle is not None
                    else f"not settled, {error:.3g} m")

        header, rule = "| broadcast rate |", "|---|"
        for self_terms in models:
            for loss in NETWORK_LOSSES:
                header += f" self terms {self_terms}, loss {loss} |"
                rule += "---|"
        rows = [header, rule]
        for rate in NETWORK_RATES:
            row = f"| {rate:g} Hz |"
            for model in models.values():
                for loss in NETWORK_LOSSES:
                    args = f"run --model {model} --jitter none --loss {loss} --broadcast-rate {rate:g}"
                    row += f" {flight(args)} |"
            rows.append(row)
        continuous = flight(f"run --model {models['local']} --broadcast-rate 0")
        rows += [f"| continuous reading | {continuous} | | | |", "",
                 "| self terms | T_link | certified without loss: f >= 1 / (T_link - 0.01 s) | "
                 "with K = 2: f >= 3 / (T_link - 0.01 s) |", "|---|---|---|---|"]
        for self_terms, model in models.items():
            t = json.loads(tool.run(f"analyze --json --bounds smallgain --model {model}"))[
                "network"]["certified_per_link_s"]
            rows.append(f"| {self_terms} | {t:.4f} s | {1 / (t - 0.01):.2f} Hz | "
                        f"{3 / (t - 0.01):.2f} Hz |")
    return "\n".join(rows) + "\n"


STABILITY_MAP = "scripts/stability_map.py --out docs/stability_map"


def stability_map(tool: Tool) -> str:
    """docs/stability_map.md: the map's tally (minutes of flights; the script, through the Python
    module of the same build)."""
    build = os.path.dirname(tool.binary)
    with tempfile.TemporaryDirectory() as tmp:
        result = subprocess.run(
            ["/usr/bin/python3", "scripts/stability_map.py", "--out", f"{tmp}/map"], cwd=ROOT,
            env=dict(os.environ, PYTHONPATH=os.path.join(build, "python"),
                     PYTHONDONTWRITEBYTECODE="1"),
            text=True, stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, check=False)
    if result.returncode != 0:
        sys.exit(f"docs_figures: {STABILITY_MAP} exited {result.returncode}:\n{result.stdout}")
    tally = result.stdout.split("\n")[0]
    return (f"```\n$ PYTHONPATH=build/python /usr/bin/python3 {STABILITY_MAP}\n{tally}\n"
            "docs/stability_map.csv docs/stability_map.png\n```\n")


# docs/rendering.md: generated polygons 9.4 m apart (swarm100's spacing) with swarm100's gains,
# flown and filmed from the CLI as a user would; wall times and peak memory vary with the load.
SCALE_GENERATE = ("generate --n {n} --radius {radius} --topology knn:4 --informed {informed} "
                  "--gains 1.5,6,5,6 --delay random:0.05:0.5:1 --seed {n} --out {tmp}/p{n}.xml")
SCALE_RENDER = "--fps 10 --width 480 --height 270"


def timed(tool: Tool, args: str):
    """(wall seconds, peak MB, output) of build/formation args under /usr/bin/time."""
    with tempfile.NamedTemporaryFile("r") as report:
        out = tool.run(f"{args}", wrap=["/usr/bin/time", "-f", "%e %M", "-o", report.name])
        wall, kb = report.read().split()[-2:]
    return float(wall), int(kb) / 1024, out


def render_scale(tool: Tool) -> str:
    """Fly and film 5 (the pentagon), 200 and 500 drones; then one fleet's render memory at two
    durations (the replay streams the CSV, so it does not grow)."""
    rows = (f"| drones | `run --duration 10` | `render --duration 3 {SCALE_RENDER}` | "
            "render's peak memory |\n|---|---|---|---|\n")
    with tempfile.TemporaryDirectory() as tmp:
        for n in (5, 200, 500):
            if n == 5:
                model = "models/pentagon5.xml"
            else:
                model = f"{tmp}/p{n}.xml"
                tool.run(SCALE_GENERATE.format(n=n, radius=1.5 * n, tmp=tmp,
                                               informed=",".join(str(i) for i in range(1, n, 20))))
            run_s, _, _ = timed(tool, f"run --model {model} --duration 10"
                                      f" --telemetry {tmp}/r.csv --summary {tmp}/r.json")
            render_s, mb, _ = timed(tool, f"render --model {model} --duration 3 {SCALE_RENDER}"
                                          f" --out {tmp}/v{n}.mp4")
            rows += f"| {n} | {run_s:.1f} s | {render_s:.1f} s | {mb:.0f} MB |\n"
        rows += "\n| `render --model` 200 drones `--fps 2 --width 160 --height 90` | peak memory |\n"
        rows += "|---|---|\n"
        for duration in (10, 40):
            _, mb, _ = timed(tool, f"render --model {tmp}/p200.xml --duration {duration} "
                                   f"--fps 2 --width 160 --height 90 --out {tmp}/m{duration}.mp4")
            rows += f"| `--duration {duration}` | {mb:.0f} MB |\n"
    return rows


# docs/safety.md: every shipped fleet flown 120 s as shipped with the barrier filter off and on
# (--safety-filter), its closest pass, collisions and settle time; the swarms take minutes, so
# their rows are kept unless --all.
SAFETY_FLEETS = [FleetRow("pentagon5.xml"), FleetRow("pentagon5_lossy.xml"),
                 FleetRow("pentagon5_pillars.xml"), FleetRow("hexagon6.xml"),
                 FleetRow("line4.xml"), FleetRow("ring20.xml"),
                 FleetRow("swarm100.xml", slow=True), FleetRow("swarm500.xml", slow=True)]
SAFETY_HEADER = (
    "| file | filter | exit | collisions | closest pass (safety distance) | obstacle clearance | "
    "formation error at the end | settle time | filter steps active / fallback |\n"
    "|---|---|---|---|---|---|---|---|---|\n")


def safety_rows(tool: Tool, row: FleetRow) -> str:
    out = ""
    for mode in ("off", "on"):
        with tempfile.TemporaryDirectory() as tmp:
            args = (f"run --model models/{row.file} --duration 120 --telemetry-rate 10 "
                    f"--safety-filter {mode} --telemetry {tmp}/run.csv --summary {tmp}/s.json")
            result = subprocess.run([tool.binary] + shlex.split(args), cwd=ROOT, text=True,
                                    stdout=subprocess.PIPE, stderr=subprocess.STDOUT, check=False)
            if result.returncode not in (0, 3):
                sys.exit(f"docs_figures: 'build/formation {args}' exited {result.returncode}:\n"
                         f"{result.stdout}")
            s = json.load(open(f"{tmp}/s.json"))
        safety = s["safety"]
        closest = safety["closest_pass"]
        obstacles = safety.get("obstacles")
        clearance = "" if obstacles is None else f"{obstacles['clearance_m']:.2f} m"
        settle = s["settle_time_s"]
        error = s["final"]["formation_error_m"]
        end = "diverged at %.1f s" % s["end_time_s"] if s["diverged"] else "0"
        out += (f"| `{row.file}` | {mode} | {end} | "
                f"{safety['collisions'] + (obstacles or {}).get('collisions', 0)} | "
                f"{closest['distance_m']:.2f} m ({closest['safety_distance_m']:.2f} m) | "
                f"{clearance} | {error:.2g} m | "
                f"{'%.1f s' % settle if settle is not None else 'not settled'} | "
                f"{safety['filter']['active_steps']} / {safety['filter']['fallback_steps']} |\n")
    return out


def safety_table(tool: Tool, committed: str, all_rows: bool) -> str:
    return SAFETY_HEADER + table_rows(tool, committed, all_rows, SAFETY_FLEETS, safety_rows)


# README.md's reference tables: each command's flags from its --help (CLI11's layout: the flag, its
# type and default, two or more spaces, the meaning, continued on lines indented past column 28).
HELP_OPTION = re.compile(r"^  (?:-h,)?(--[a-z][a-z0-9-]*)((?: \S+)*?)(?:\s{2,}(\S.*))?$")


def cell(text: str) -> str:
    return text.replace("|", "\\|")


def flag_table(command: str):
    """| flag | value | default | meaning | of `build/formation COMMAND --help`."""

    def make(tool: Tool) -> str:
        rows, current = [], None
        lines = tool.run(f"{command} --help").split("\n")
        for line in lines[next(i for i, l in enumerate(lines) if l == "Options:") + 1:]:
            m = HELP_OPTION.match(line)
            if m:
                spec = m.group(2).strip()
                kind, _, default = spec.partition("=")
                required = kind.endswith(" REQUIRED")
                kind = kind.replace(" REQUIRED", "")
                current = [m.group(1), kind, "(required)" if required else default,
                           m.group(3) or ""]
                if m.group(1) != "--help":
                    rows.append(current)
            elif current is not None and line.startswith(" " * 28) and line.strip():
                current[3] = (current[3] + " " + line.strip()).strip()
        text = "| flag | value | default | meaning |\n|---|---|---|---|\n"
        for flag, kind, default, meaning in rows:
            value = f"`{cell(kind)}`" if kind else "(none)"
            shown = f"`{cell(default)}`" if default and default != "(required)" else default
            text += f"| `{flag}` | {value} | {shown} | {cell(meaning)} |\n"
        return text

    return make


def view_keys(tool: Tool) -> str:
    """| input | action | of the controls `build/formation view --help` lists after its flags (the
    table the window's `h` shows, render/viewer_controls.cc)."""
    lines = tool.run("view --help").split("\n")
    start = next(i for i, l in enumerate(lines) if l.startswith("Keys and mouse")) + 1
    text = "| key or mouse | what it does |\n|---|---|\n"
    for line in lines[start:]:
        if not line.strip():
            break
        m = re.match(r"^  (\S.*?)\s{2,}(\S.*)$", line)
        if not m:
            sys.exit(f"docs_figures: view --help: not a control line: {line!r}")
        text += f"| `{cell(m.group(1))}` | {cell(m.group(2))} |\n"
    return text


# The meaning of every telemetry column and summary key. The tables are made from what the tool
# writes (a 1 s run of the lossy pentagon, over packets, so that every optional part is there):
# a column or key the tool writes that has no meaning here, or a meaning of one it no longer
# writes, stops the rewrite, so the tables cannot drift from the tool.
TELEMETRY_COLUMNS = {
    "t": "time [s]",
    "tau": "the delay tau(t) [s] of a continuous-reading run; under packets the largest age of "
           "information over all links",
    "NAME_x": "drone NAME's position x [m], world frame",
    "NAME_y": "position y [m]",
    "NAME_theta": "heading theta [rad], unwrapped (0 along +x)",
    "NAME_v": "forward speed v along the heading [m/s]",
    "NAME_omega": "yaw rate omega [rad/s]",
    "NAME_F": "thrust F [N]",
    "NAME_torque": "yaw torque input Gamma [N m] (docs/model.md)",
    "NAME_thrust_rate": "thrust-rate input alpha [N/s]",
    "NAME_aoi": "packets only: the largest age of information over NAME's in-links [s]",
    "NAME_lost": "packets only: packets lost on NAME's in-links since t = 0 (a running count)",
    "min_clearance": "the smallest gap |xi_i - xi_j| - r_i - r_j between two drones [m] "
                     "(negative: they overlap; docs/safety.md)",
}
# Written only by `view` (the reference run has no push): tests/flight/telemetry_test.cc checks
# their names and place (after the ages, before min_clearance).
OPTIONAL_TELEMETRY_COLUMNS = {
    "NAME_push_x": "`view` only: the force of a push on NAME [N], world x, from t to the next step "
                   "(0: none; src/flight/pushes.h)",
    "NAME_push_y": "`view` only: the same, world y",
}
SUMMARY_KEYS = {
    "model": "the fleet file, as given",
    "drones": "drone names, in `formation/drones` order",
    "duration_s": "the requested flight time [s]",
    "end_time_s": "when the flight ended [s] (earlier when it diverged or stopped)",
    "gains": "k1..k4 flown",
    "delay": "the delay law flown (its spec)",
    "offsets": "Delta_i per drone, [x, y] [m]",
    "colours": "each drone's model colour, RGB in [0, 1] (the figures draw it)",
    "target_velocity": "xi* [m/s], [x, y]",
    "final": "the metrics at the end (docs/model.md, \"Metrics\")",
    "final.formation_error_m": "max over drones of the distance to the slot [m]",
    "final.velocity_error_mps": "max over drones of |xi'_i - xi*| [m/s] (true world velocity)",
    "final.heading_error_deg": "max over drones of |theta_i - theta*| [deg]",
    "final.max_sideslip_mps": "max lateral speed over drones after 5 s [m/s]",
    "final.max_sideslip_ratio": "the same divided by the speed",
    "settle_time_s": "from then on the formation error stayed below 1 m (null: it ends above)",
    "diverged": "the run stopped at a divergence threshold, a NaN or a MuJoCo warning",
    "converged": "the one convergence criterion (docs/model.md, \"Convergence\")",
    "safety": "separation: closest pass, collisions, the filter's counts (docs/safety.md)",
    "network": "packets only: the network flown and its counts",
    "network.broadcast_rate_hz": "f [Hz]",
    "network.loss": "the loss law",
    "network.jitter": "the jitter law",
    "network.self_terms": "`delayed` or `local` (models/README.md)",
    "network.seed": "the loss and jitter seed",
    "network.packets_sent": "over all links",
    "network.packets_lost": "over all links",
    "network.packets_late": "arrived after a newer packet, dropped",
    "network.max_age_s": "the largest age of information [s]",
    "network.links": "per link: `from`, `to`, `sent`, `lost`, `late`, `max_age_s`, "
                     "`mean_age_s`",
}
# Written only in some runs: the reason of a diverged run, the per-link laws when links have
# their own.
OPTIONAL_SUMMARY_KEYS = {
    "divergence_reason": "why it diverged (a diverged run only)",
    "network.link_laws": "the per-link laws, when links have their own (`--links`)",
}
REFERENCE_RUN = "run --model models/pentagon5_lossy.xml --duration 1"


def reference_run(tool: Tool):
    """(the telemetry header, the summary) of REFERENCE_RUN."""
    with tempfile.TemporaryDirectory() as tmp:
        tool.run(f"{REFERENCE_RUN} --telemetry {tmp}/r.csv --summary {tmp}/s.json")
        header = open(f"{tmp}/r.csv").readline().strip().split(",")
        return header, json.load(open(f"{tmp}/s.json"))


def described(found: List[str], meanings: dict, optional: dict, what: str) -> str:
    missing = [k for k in found if k not in meanings and k not in optional]
    stale = [k for k in meanings if k not in found]
    if missing or stale:
        sys.exit(f"docs_figures: {what}: no meaning in docs_figures.py for {missing}; "
                 f"meanings of what {REFERENCE_RUN} no longer writes: {stale}")
    rows = "".join(f"| `{k}` | {cell(meanings[k])} |\n" for k in found)
    return rows + "".join(f"| `{k}` | {cell(v)} |\n" for k, v in optional.items())


def telemetry_table(tool: Tool) -> str:
    header, _ = reference_run(tool)
    names = []
    for column in header:
        name = re.sub(r"^d\d+_", "NAME_", column)
        if name not in names:
            names.append(name)
    return ("| column | meaning |\n|---|---|\n" +
            described(names, TELEMETRY_COLUMNS, OPTIONAL_TELEMETRY_COLUMNS, "telemetry columns"))


def summary_table(tool: Tool) -> str:
    _, summary = reference_run(tool)
    keys = []
    for key, value in summary.items():
        keys.append(key)
        if key in ("final", "network"):
            keys += [f"{key}.{k}" for k in value]
    return ("| key | meaning |\n|---|---|\n" +
            described(keys, SUMMARY_KEYS, OPTIONAL_SUMMARY_KEYS, "summary keys"))


@dataclasses.dataclass
class Figure:
    doc: str  # relative to the repository root
    name: str
    make: Callable  # (tool) -> text, or (tool, committed, all_rows) -> text when `partial`
    slow: bool = False
    partial: bool = False


FIGURES: List[Figure] = [
    Figure("README.md", "default-run", fenced(shell("run" + RUN_OUTPUTS, tail=1))),
    Figure("README.md", "default-analyze", fenced(shell("analyze"))),
    *[Figure("README.md", f"flags-{c}", flag_table(c))
      for c in ("run", "render", "view", "plot", "analyze", "design", "generate", "sweep")],
    Figure("README.md", "view-keys", view_keys),
    Figure("README.md", "telemetry-columns", telemetry_table),
    Figure("README.md", "summary-keys", summary_table),
    Figure("models/README.md", "lossy-analyze",
           fenced(shell("analyze --model models/pentagon5_lossy.xml --bounds smallgain", tail=4))),
    Figure("models/README.md", "fleet-table", fleet_table, partial=True),
    Figure("docs/errata.md", "paper-gains-analyze",
           shell("analyze --gains 2,2,2.5,4 --json", indent="    ",
                 shown="build/formation analyze --gains 2,2,2.5,4 --json | "
                       "grep -E 'spectral|status'",
                 filters=(lambda t: "".join(l + "\n" for l in t.split("\n")
                                            if re.search("spectral|status", l)),))),
    Figure("docs/errata.md", "paper-gains-run",
           shell("run --gains 2,2,2.5,4" + RUN_OUTPUTS, indent="    ", ok=(3,),
                 filters=(lambda t: re.sub(r" \(telemetry .*\)$", " (...)", t, flags=re.M),))),
    Figure("docs/errata.md", "hand-picked-analyze",
           shell("analyze --gains 1,3,4,4", indent="    ")),
    Figure("docs/small_gain.md", "long-rings", long_rings),
    Figure("models/README.md", "ring20-hand-picked",
           fenced(lambda tool: shell(
               "analyze --model models/ring20.xml --gains 1,3,4,4 --bounds exact --json",
               shown="build/formation analyze --model models/ring20.xml --gains 1,3,4,4 "
                     "--bounds exact --json | grep -E 'spectral|status'",
               filters=(lambda t: "".join(l + "\n" for l in t.split("\n")
                                          if re.search("spectral|status", l)),))(tool) +
               shell("run --model models/ring20.xml --gains 1,3,4,4" + RUN_OUTPUTS, tail=1)(tool))),
    Figure("docs/stability_map.md", "stability-map", stability_map, slow=True),
    Figure("docs/network.md", "network-rates", network_rates),
    Figure("docs/rendering.md", "render-scale", render_scale, slow=True),
    Figure("docs/safety.md", "safety-table", safety_table, partial=True),
    Figure("docs/events.md", "failure-run",
           fenced(shell("run --model models/pentagon5_failure.xml --duration 80" + RUN_OUTPUTS,
                        tail=1))),
    Figure("docs/events.md", "failure-analyze",
           fenced(shell("analyze --model models/pentagon5_failure.xml --bounds smallgain,exact",
                        tail=8))),
    Figure("docs/events.md", "flapping-analyze",
           fenced(shell("analyze --events '20 link_down d3->d2 2 every 10' "
                        "--bounds theorem2,smallgain,exact", tail=9))),
    Figure("docs/events.md", "swarm-failures-run",
           fenced(shell("run --model models/swarm100_failures.xml --duration 200" + RUN_OUTPUTS,
                        tail=1)), slow=True),
]


def blocks(text: str, doc: str):
    """(name, start, end) of each marked block's content."""
    for m in BEGIN.finditer(text):
        end = text.find(END, m.end())
        if end < 0:
            sys.exit(f"docs_figures: {doc}: block '{m.group(1)}' has no {END}")
        yield m.group(1), m.end(), end


def update(tool: Tool, check: bool, all_figures: bool, root: str, figures=None) -> bool:
    """Rewrites (or compares) every block of `figures` (default: all); returns whether all
    matched."""
    matched = True
    by_doc = {}
    for figure in FIGURES if figures is None else figures:
        by_doc.setdefault(figure.doc, []).append(figure)
    for doc, figures in by_doc.items():
        path = os.path.join(root, doc)
        text = open(path).read()
        found = {name: (start, end) for name, start, end in blocks(text, doc)}
        listed = {f.name for f in FIGURES if f.doc == doc}
        for name in found:
            if name not in listed:
                sys.exit(f"docs_figures: {doc}: block '{name}' is not listed in FIGURES")
        replacements = []  # (start, end, text), spliced by position: a block may be empty
        for figure in figures:
            if figure.name not in found:
                sys.exit(f"docs_figures: {doc}: no block '{figure.name}' "
                         f"(<!-- docs_figures: {figure.name} --> ... {END})")
            start, end = found[figure.name]
            committed = text[start:end]
            if figure.slow and not all_figures:
                continue
            made = (figure.make(tool, committed, all_figures) if figure.partial
                    else figure.make(tool))
            if not same_figure(committed, made):
                matched = False
                if check:
                    sys.stdout.writelines(difflib.unified_diff(
                        committed.splitlines(True), made.splitlines(True),
                        f"{doc} ({figure.name}, committed)",
                        f"{doc} ({figure.name}, from the tool)"))
                    print(f"docs_figures: {doc} ({figure.name}): {difference(committed, made)}")
                replacements.append((start, end, made))
        new_text = text
        for start, end, made in sorted(replacements, reverse=True):
            new_text = new_text[:start] + made + new_text[end:]
        if not check and new_text != text:
            with tempfile.NamedTemporaryFile("w", dir=os.path.dirname(path), delete=False) as f:
                f.write(new_text)
            os.replace(f.name, path)
            print(f"docs_figures: rewrote {doc}")
    return matched


# Pairs of blocks the comparison must tell apart (False) or take as the same figure (True).
COMPARISON_CASES = [
    ("pentagon5: 0.5 s", "pentagon6: 0.5 s", False),  # digits in a word are text
    ("gains k1 k2 on d3", "gains k1 k3 on d3", False),
    ("models/ring20.xml sin2:0.15", "models/ring21.xml sin2:0.15", False),
    ("MuJoCo 2.2.2", "MuJoCo 2.2.3", False),  # a dotted run is text
    ("abscissa 0.1294810882413781,", "abscissa 0.129481088241378,", True),  # last bits
    ("abscissa 0.1294810882413781,", "abscissa 0.1294811,", False),
    ("617.2612345678901 s", "617.2612345678789 s", True),  # 2e-14 relative, far above the floor
    ("-0.1520 and 0.4086 s", "-0.1520 and 0.4087 s", False),  # a table's 4th digit
    ("+0.1195 (unstable)", "-0.1195 (unstable)", False),
    ("root at -1e-17", "root at 2e-17", True),  # the absolute floor near 0
    ("10 SDPs", "10 SDPs, 1 more", False),
]


def relative_change(block: str, relative: float) -> str:
    """The block with its longest number scaled by (1 + relative)."""
    m = max(NUMBER.finditer(block), key=lambda m: len(m.group()))
    changed = repr(float(m.group()) * (1 + relative))
    if changed == m.group():
        sys.exit(f"docs_figures: --self-test: {relative:g} does not change {m.group()}")
    return block[:m.start()] + changed + block[m.end():]


def self_test(tool: Tool) -> None:
    """The check's twins, on a copy of the docs: a changed figure fails the check; a 17-digit
    number changed in its last digits (1e-14 relative, as another CPU's kernel prints it) passes
    and is not rewritten, changed by 1e-6 relative it fails; digits in a word are text."""
    for committed, made, same in COMPARISON_CASES:
        if same_figure(committed, made) != same:
            sys.exit(f"docs_figures: --self-test: {committed!r} vs {made!r} should "
                     f"{'match' if same else 'differ'}")
    with tempfile.TemporaryDirectory() as copy:
        for figure in FIGURES:
            os.makedirs(os.path.join(copy, os.path.dirname(figure.doc)), exist_ok=True)
            text = open(os.path.join(ROOT, figure.doc)).read()
            open(os.path.join(copy, figure.doc), "w").write(text)

        def edit(figure: Figure, change: Callable[[str], str]) -> str:
            """Writes the copy's doc with the figure's committed block changed; returns it."""
            text = open(os.path.join(ROOT, figure.doc)).read()
            name, start, end = next(b for b in blocks(text, figure.doc) if b[0] == figure.name)
            edited = text[:start] + change(text[start:end]) + text[end:]
            open(os.path.join(copy, figure.doc), "w").write(edited)
            return edited

        def check(figure: Figure) -> bool:
            with contextlib.redirect_stdout(io.StringIO()):  # the diff of an expected failure
                return update(tool, check=True, all_figures=False, root=copy, figures=[figure])

        first = FIGURES[0]
        edit(first, lambda b: re.sub(r"\d", lambda m: str((int(m.group()) + 1) % 10), b, 1))
        if check(first):
            sys.exit("docs_figures: --self-test: a changed figure passed the check")
        # A JSON number from LAPACK's arithmetic, quoted in full (17 digits).
        json_figure = next(f for f in FIGURES if f.name == "paper-gains-analyze")
        last_bits = edit(json_figure, lambda b: relative_change(b, 1e-14))
        if not check(json_figure):
            sys.exit("docs_figures: --self-test: a change in the last digits failed the check")
        update(tool, check=False, all_figures=False, root=copy, figures=[json_figure])
        if open(os.path.join(copy, json_figure.doc)).read() != last_bits:
            sys.exit("docs_figures: --self-test: a block within the tolerance was rewritten")
        edit(json_figure, lambda b: relative_change(b, 1e-6))
        if check(json_figure):
            sys.exit("docs_figures: --self-test: a change of 1e-6 passed the check")
    print("docs_figures: --self-test: a changed figure and a number off by 1e-6 are caught; "
          "a change in the last digits (1e-14) passes and is kept")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--check", action="store_true", help="compare, do not write")
    parser.add_argument("--all", action="store_true", help="the slow figures too")
    parser.add_argument("--build", default=os.path.join(ROOT, "build"), help="the build folder")
    parser.add_argument("--self-test", action="store_true",
                        help="show that --check fails on a changed figure")
    parser.add_argument("--figures", metavar="NAMES",
                        help="comma list of block names: only these (e.g. --all --figures "
                             "fleet-table)")
    args = parser.parse_args()
    tool = Tool(os.path.abspath(args.build))
    if args.self_test:
        self_test(tool)
        return
    figures = None
    if args.figures is not None:
        names = [n for n in args.figures.split(",") if n]
        known = [f.name for f in FIGURES]
        unknown = [n for n in names if n not in known]
        if unknown or not names:
            parser.error(f"--figures: unknown block {', '.join(unknown) or '(none given)'}; "
                         f"expected a comma list of {', '.join(known)}")
        figures = [f for f in FIGURES if f.name in names]
    if not update(tool, args.check, args.all, ROOT, figures):
        if args.check:
            sys.exit("docs_figures: the docs above differ from what the tool prints; "
                     "run scripts/docs_figures.py to rewrite them")


if __name__ == "__main__":
    main()
