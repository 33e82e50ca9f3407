#!/usr/bin/env python3
"""The empirical stability map of a fleet: flights over constant delay T x gain scale s, with the
exact constant-delay margin and the certified curves drawn on top.

    PYTHONPATH=build/python /usr/bin/python3 scripts/stability_map.py [--out out/stability_map]

Every cell is one MuJoCo flight of the fleet with gains s k (k the model's) and delay const:T
(formation.sweep, all cores). A cell is `converged` in the one sense of docs/model.md
("Convergence"), the sweep row's `converged`: not diverged, the formation error below 1 m over at
least the last 10 s, the final velocity error below 1 m/s. For each s the exact constant-delay
margin and the certified T_max (Theorem 1 at d = 0, Theorem 2, the small-gain certificate;
formation.analyze) are the curves. The theory says every cell under a certified curve converges,
but not how fast: a cell under a certified curve that did not converge within --duration is flown
again for --long-duration (column `converged_long`), and check_certified_inside() requires every
such cell to converge in one flight or the other; the script exits 1 if one does not.

Writes OUT.csv (one row per cell: s, T, converged, converged_long and the sweep's columns) and
OUT.png.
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
    # The tool's own criterion (src/flight/convergence.h), not one of this script's.
    table["converged"] = table["converged"].fillna(False).astype(bool)
    return table


def under_certified(cells, bounds):
    """A mask of the cells at or under some certified curve of their gain scale."""
    mask = np.zeros(len(cells), dtype=bool)
    for _, b in bounds.iterrows():
        for key in CERTIFIED:
            tmax = b[key]
            if tmax is None or not np.isfinite(tmax) or tmax <= 0:
                continue
            mask |= ((cells["s"] == b["s"]) & (cells["T"] <= tmax)).to_numpy()
    return mask


def refly_unconverged(model, cells, bounds, long_duration, threads=None, progress=True):
    """Flies again, for long_duration, every cell under a certified curve that did not converge
    in its flight, and sets its `converged_long` (NaN for the cells not flown again). Why: the
    certificates promise convergence, not its speed; at s = 0.6 the delay-free loop decays at
    0.029 /s, so a minute shrinks the error only by e^(-0.029 x 60) = 0.18."""
    cells = cells.copy()
    cells["converged_long"] = np.nan
    again = cells[under_certified(cells, bounds) & ~cells["converged"].to_numpy()]
    if again.empty:
        return cells
    table = formation.sweep(
        {"model": model, "duration": long_duration},
        [{"gain_scale": s, "delay": d} for s, d in zip(again["gain_scale"], again["delay"])],
        threads=threads,
        progress=progress,
    )
    converged = {(s, d): bool(c) for s, d, c in
                 zip(table["gain_scale"], table["delay"], table["converged"].fillna(False))}
    cells["converged_long"] = cells["converged_long"].astype(object)
    for index, row in again.iterrows():
        cells.at[index, "converged_long"] = converged[(row["gain_scale"], row["delay"])]
    return cells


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
    """The cells at or under a certified curve that converged neither in their flight nor in
    the longer one of refly_unconverged ([] when the theory holds)."""
    long = cells["converged_long"] if "converged_long" in cells else [np.nan] * len(cells)
    bad = []
    for _, b in bounds.iterrows():
        for key in CERTIFIED:
            tmax = b[key]
            if tmax is None or not np.isfinite(tmax) or tmax <= 0:
                continue
            for (_, c), later in zip(cells.iterrows(), long):
                if c["s"] == b["s"] and c["T"] <= tmax and not c["converged"] and later is not True:
                    bad.append((key, c["s"], c["T"], tmax))
    return bad


def draw(cells, bounds, path, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(8, 5.5), dpi=120)
    long = (cells["converged_long"] if "converged_long" in cells
            else np.full(len(cells), np.nan, dtype=object))
    late = np.array([c is True for c in long])
    ok = cells[cells["converged"].to_numpy()]
    slow = cells[late]
    no = cells[~cells["converged"].to_numpy() & ~late]
    ax.scatter(ok["T"], ok["s"], marker="s", s=40, color="#7fc97f", label="flight converged")
    if not slow.empty:
        ax.scatter(slow["T"], slow["s"], marker="s", s=40, facecolors="none",
                   edgecolors="#1b7837", label="converged in the longer flight only")
    ax.scatter(no["T"], no["s"], marker="x", s=30, color="#d7301f",
               label="flight did not converge")
    ax.plot(bounds["exact_margin_s"], bounds["s"], "k-", lw=2, label="exact constant-delay margin")
    styles = {"theorem1_tmax_s": "b--", "theorem2_tmax_s": "m-.", "smallgain_tmax_s": "c:"}
    for key, label in CERTIFIED.items():
        if bounds[key].notna().any():
            ax.plot(bounds[key], bounds["s"], styles[key], lw=2, label=f"certified: {label}")
    ax.set_xlabel("constant delay T [s]")
    ax.set_ylabel("gain scale kappa (gains kappa k)")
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
    parser.add_argument("--long-duration", type=float, default=600.0,
                        help="simulated s of the second flight of a cell under a certified curve "
                             "that did not converge in the first")
    parser.add_argument("--threads", type=int, default=None)
    args = parser.parse_args()
    if not args.long_duration >= args.duration:
        parser.error(f"--long-duration: expected at least --duration ({args.duration:g} s), "
                     f"got {args.long_duration:g}")

    def span(text):
        lo, hi, n = text.split(":")
        return [round(v, 6) for v in np.linspace(float(lo), float(hi), int(n))]

    scales, delays = span(args.scales), span(args.delays)
    cells = fly_map(args.model, scales, delays, args.duration, args.threads)
    bounds = curves(args.model, scales)
    cells = refly_unconverged(args.model, cells, bounds, args.long_duration, args.threads)
    os.makedirs(os.path.dirname(args.out) or ".", exist_ok=True)
    merged = cells.merge(bounds, on="s", suffixes=("", "_curve"))
    tmp = args.out + ".csv.tmp"
    merged.to_csv(tmp, index=False)
    os.replace(tmp, args.out + ".csv")
    fleet = formation.load_fleet(args.model)
    draw(cells, bounds, args.out + ".png",
         f"{fleet.name}: {len(cells)} flights of {args.duration:g} s, gains kappa x {tuple(fleet.gains)}")
    bad = check_certified_inside(cells, bounds)
    converged = int(cells["converged"].sum())
    again = cells["converged_long"].notna()
    late = int((cells["converged_long"] == True).sum())  # noqa: E712 (an object column)
    print(f"{len(cells)} flights of {args.duration:g} s: {converged} converged, "
          f"{len(cells) - converged} did not; {int(again.sum())} under a certified curve flown "
          f"again for {args.long_duration:g} s: {late} converged; cells under a certified curve "
          f"that did not converge: {len(bad)}")
    print(f"{args.out}.csv {args.out}.png")
    for key, s, t, tmax in bad:
        print(f"  {key}: s = {s}, T = {t} <= {tmax:.4f} did not converge", file=sys.stderr)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
