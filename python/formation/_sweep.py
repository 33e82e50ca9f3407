"""formation.sweep: many flights of one scenario, on local cores or a Dask cluster.

The cases, their ids, the rows and the journal are the C++ library's (src/sweep.h, the same as
`formation sweep`); this file only chooses where the flights run and collects the rows.
"""

import json
import os

from formation import _formation
from formation import Fleet, InputError, _Keywords, _model_path


def _fly_case_json(case_json):
    """One resolved case -> its row, as JSON text (what a Dask worker runs; the GIL is released)."""
    return _formation._run_sweep_case(case_json)


def _model(model, keyword):
    """A case's fleet file: a Fleet's source, or a path found as --model finds it (a shipped
    fleet's name from any folder)."""
    if isinstance(model, Fleet):
        return model.source
    return _formation._resolve_model_path(_model_path(model, keyword))


def _overrides(overrides, keyword):
    """A dict of overrides with its model (a Fleet or a path) as the fleet file's path."""
    if not isinstance(overrides, dict):
        return overrides  # the C++ check names the case and what it expected
    out = dict(overrides)
    if out.get("model") is not None:
        out["model"] = _model(out["model"], f"{keyword}: model")
    return out


def _base(base):
    """The base overrides: None, a fleet (a Fleet or a path: {"model": its file}) or a dict."""
    if base is None:
        return {}
    if isinstance(base, dict):
        return _overrides(base, "base")
    if not isinstance(base, (Fleet, str, os.PathLike)):
        raise InputError("base: expected a dict of overrides, a fleet file's path or a "
                         f"formation.Fleet, got {base!r}")
    return {"model": _model(base, "base")}


def expand_sweep(base, grid_or_cases):
    """The resolved cases (dicts with their "id") of a sweep, in order; InputError on a bad one."""
    with _Keywords("formation.sweep", "base", "grid_or_cases", "network",
                   flags={"--model": "model"}):
        sweep = {"base": _base(base)}
        if isinstance(grid_or_cases, dict):
            grid = dict(grid_or_cases)
            if isinstance(grid.get("model"), (list, tuple)):
                grid["model"] = [_model(m, "grid: model") for m in grid["model"]]
            sweep["grid"] = grid
        else:
            sweep["cases"] = [_overrides(c, f"case {i}") for i, c in enumerate(grid_or_cases)]
        return json.loads(_formation._expand_sweep(json.dumps(sweep), "sweep"))


def sweep(base, grid_or_cases, client=None, out=None, threads=None, progress=True):
    """Flies every case of a sweep -> pandas DataFrame, one row per case, in case order.

    base:           a fleet (a Fleet or its file's path: every case flies it), or a dict of
                    overrides applied to every case: model (a Fleet or a fleet file, found as
                    --model finds it; default models/pentagon5.xml; so may a case's model
                    be), gains ("k1,k2,k3,k4" or 4 numbers), gain_scale,
                    delay (a law), seed (of a random: delay law), network (a dict with any of
                    broadcast_rate, loss, jitter, links: the flags --broadcast-rate, --loss,
                    --jitter, --links), duration [s] (default 60), bounds (True: also the
                    certified bounds and the exact margin)
    grid_or_cases:  a dict {key: [values]} (every combination, the last sorted key fastest) or a
                    list of override dicts (the cases as listed)
    client:         None: the local cores (the C++ thread pool, GIL released); a
                    dask.distributed.Client: each case is a task on the cluster's workers (key
                    "formation-case-<id>"; a case lost with a worker is run again by Dask, and
                    comes back once). Model paths must then be valid on the workers.
    out:            a JSON Lines journal: each finished row is appended (and fsynced) as it
                    arrives; cases already in it are not flown again, so an interrupted sweep
                    resumes where it stopped
    threads:        local flights at once (None: every core)
    progress:       True: a tqdm bar; False: none; a callable progress(row, done, total): called
                    after each finished case, returning False stops the sweep (rows so far are
                    returned; with out= the rest can be resumed later)

    Columns: id, model, k1..k4, gain_scale, delay, seed, broadcast_rate_hz, loss, jitter,
    link_laws, duration_s, end_time_s, mid_formation_error_m, formation_error_m,
    velocity_error_mps, heading_error_deg, max_sideslip_mps, max_sideslip_ratio, settle_time_s,
    diverged, converged (docs/model.md, "Convergence"), divergence_reason, max_age_s, packets_lost (the network's columns null for a flight
    that reads continuously; and d,
    spectral_abscissa, exact_margin_s, theorem1_tmax_s, theorem2_tmax_s, smallgain_tmax_s,
    analysis_status with bounds). Bad cases raise InputError before any flight, naming the case
    and its key (a network key as network['loss']).
    """
    import pandas

    cases = expand_sweep(base, grid_or_cases)
    total = len(cases)
    journal = _formation._SweepJournal(str(out)) if out is not None else None
    done_before = sum(1 for c in cases if journal is not None and journal.contains(c["id"]))
    user_callback = progress if callable(progress) else None
    bar = None
    if progress:
        from tqdm import tqdm

        bar = tqdm(total=total, initial=done_before, unit="flight", desc="sweep", leave=False)

    def on_row(row, done, total_):
        if bar is not None:
            bar.update(1)
        if user_callback is not None:
            return user_callback(row, done, total_)
        return True

    try:
        if client is None:
            result = _formation._run_sweep(
                json.dumps(cases), 0 if threads is None else int(threads), journal, on_row
            )
            rows = result["rows"]
        else:
            rows = _run_on_dask(client, cases, journal, done_before, on_row)
    finally:
        if bar is not None:
            bar.close()
    bounds = any(c["bounds"] for c in cases)
    columns = _formation._sweep_columns(bounds)
    return pandas.DataFrame([r for r in rows if r is not None], columns=columns)


def _run_on_dask(client, cases, journal, done_before, on_row):
    """Submits the cases not in the journal, appends each row as it arrives (here, on the
    client: one writer), returns the rows in case order (None for a case not run)."""
    from distributed import as_completed

    finished = json.loads(journal.rows_json()) if journal is not None else {}
    rows = [finished.get(c["id"]) for c in cases]
    index = {c["id"]: i for i, c in enumerate(cases)}
    futures = [
        client.submit(_fly_case_json, json.dumps(c), key="formation-case-" + c["id"], pure=False)
        for c in cases
        if c["id"] not in finished
    ]
    done = done_before
    try:
        for future in as_completed(futures):
            text = future.result()
            row = json.loads(text)
            if journal is not None:
                journal.append_json(text)
            rows[index[row["id"]]] = row
            done += 1
            keep_going = on_row(row, done, len(cases))
            if keep_going is not None and not keep_going:
                break
    finally:
        client.cancel([f for f in futures if not f.done()])
    return rows
