#!/usr/bin/env python3
"""The empirical stability map of a fleet (issue 13): flights over constant delay T x gain scale s,
with the exact constant-delay margin and the certified curves drawn on top.

    PYTHONPATH=build/python /usr/bin/python3 scripts/stability_map.py [--out out/stability_map]

Every cell is one MuJoCo flight of the fleet with gains s k (k the model's) and delay const:T
(formation.sweep, all cores). A cell is `converged` when the flight did not diverge and its
formation error at the end is below its error half-way (the formation is closing), else
`diverged`. For each s the exact constant-delay margin and the certified T_max (Theorem 1 at
d = 0, Theorem 2, the small-gain certificate; formation.analyze) are the curves. The theory says
every cell under a certified curve converges: check_certified_inside() verifies it on the flown
grid, and the script exits 1 if it does not hold.

Writes OUT.csv (one row per cell: s, T, converged and the sweep's columns) and OUT.png.
"""

import argparse
import os
import sys

import numpy as np

import formation

CERTIFIED = {
    "theorem1_tmax_s": "Theorem 1 (d = 0)",
    "theorem2_tmax_s": "Theorem 2",
    "smallgain_tmax_s": "small-gain",
}


def fly_map(model, scales, delays, duration, threads=None, progress=True):
    """The cells: a DataFrame with s, T, converged and the sweep's row of each flight."""
    table = formation.sweep(
        {"model": model, "duration": duration},
        {"gain_scale": list(scales), "delay": [f"const:{t!r}" for t in delays]},
        threads=threads,
        progress=progress,
    )
    table["s"] = table["gain_scale"]
    table["T"] = [float(d.split(":")[1]) for d in table["delay"]]
    closing = table["formation_error_m"] < table["mid_formation_error_m"]
    table["converged"] = (~table["diverged"].astype(bool)) & closing.fillna(False)
    return table


def curves(model, scales, bounds="theorem1,theorem2,smallgain,exact"):
    """Per scale: the exact margin and the certified T_max at d = 0 (None where not computed)."""
    fleet = formation.load_fleet(model)
    rows = []
    for s in scales:
        report = formation.analyze(model=model, gains=[s * k for k in fleet.gains], d=0,
                                   bounds=bounds)
        row = {"s": s, "exact_margin_s": report["exact_margin_s"],
               "spectral_abscissa": report["spectral_abscissa"]}
        for key in CERTIFIED:
            row[key] = report.get(key)
        rows.append(row)
    import pandas

    return pandas.DataFrame(rows)


def check_certified_inside(cells, bounds):
    """The cells at or under a certified curve that did not converge ([] when the theory holds)."""
    bad = []
    for _, b in bounds.iterrows():
        for key in CERTIFIED:
            tmax = b[key]
            if tmax is None or not np.isfinite(tmax) or tmax <= 0:
                continue
            under = cells[(cells["s"] == b["s"]) & (cells["T"] <= tmax)]
            for _, c in under[~under["converged"]].iterrows():
                bad.append((key, c["s"], c["T"], tmax))
    return bad


def draw(cells, bounds, path, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5.5), dpi=120)
    ok = cells[cells["converged"]]
    no = cells[~cells["converged"]]
    ax.scatter(ok["T"], ok["s"], marker="s", s=40, color="#7fc97f", label="flight converged")
    ax.scatter(no["T"], no["s"], marker="x", s=30, color="#d7301f", label="flight diverged")
    ax.plot(bounds["exact_margin_s"], bounds["s"], "k-", lw=2, label="exact constant-delay margin")
    styles = {"theorem1_tmax_s": "b--", "theorem2_tmax_s": "m-.", "smallgain_tmax_s": "c:"}
    for key, label in CERTIFIED.items():
        if bounds[key].notna().any():
            ax.plot(bounds[key], bounds["s"], styles[key], lw=2, label=f"certified: {label}")
    ax.set_xlabel("constant delay T [s]")
    ax.set_ylabel("gain scale s (gains s k)")
    ax.set_title(title)
    ax.set_xlim(min(cells["T"]) - 0.02, max(cells["T"]) + 0.02)
    ax.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    tmp = path + ".tmp.png"
    fig.savefig(tmp)
    os.replace(tmp, path)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--model", default="models/pentagon5.xml")
    parser.add_argument("--out", default="out/stability_map", help="OUT.csv and OUT.png")
    parser.add_argument("--scales", default="0.6:3:40", help="LO:HI:N gain scales")
    parser.add_argument("--delays", default="0:0.8:51", help="LO:HI:N constant delays [s]")
    parser.add_argument("--duration", type=float, default=60.0, help="simulated s per flight")
    parser.add_argument("--threads", type=int, default=None)
    args = parser.parse_args()

    def span(text):
        lo, hi, n = text.split(":")
        return [round(v, 6) for v in np.linspace(float(lo), float(hi), int(n))]

    scales, delays = span(args.scales), span(args.delays)
    cells = fly_map(args.model, scales, delays, args.duration, args.threads)
    bounds = curves(args.model, scales)
    os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
    merged = cells.merge(bounds, on="s", suffixes=("", "_curve"))
    tmp = args.out + ".csv.tmp"
    merged.to_csv(tmp, index=False)
    os.replace(tmp, args.out + ".csv")
    fleet = formation.load_fleet(args.model)
    draw(cells, bounds, args.out + ".png",
         f"{fleet.name}: {len(cells)} flights of {args.duration:g} s, gains s x {tuple(fleet.gains)}")
    bad = check_certified_inside(cells, bounds)
    converged = int(cells["converged"].sum())
    print(f"{len(cells)} flights: {converged} converged, {len(cells) - converged} diverged; "
          f"cells under a certified curve that did not converge: {len(bad)}")
    print(f"{args.out}.csv {args.out}.png")
    for key, s, t, tmax in bad:
        print(f"  {key}: s = {s}, T = {t} <= {tmax:.4f} did not converge", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
