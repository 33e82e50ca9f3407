"""scripts/stability_map.py on a small grid: the certified curve lies inside the converged cells
(docs/model.md, "Convergence")."""

import importlib.util

import pytest

from conftest import SOURCE_DIR


@pytest.fixture(scope="module")
def stability_map():
    spec = importlib.util.spec_from_file_location("stability_map",
                                                  SOURCE_DIR / "scripts" / "stability_map.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_the_certified_curve_lies_inside_the_converged_region(stability_map, pentagon, tmp_path):
    scales, delays = [1.0, 2.0], [0.1, 0.2, 0.3, 0.6]
    cells = stability_map.fly_map(pentagon, scales, delays, duration=30, threads=2,
                                  progress=False)
    bounds = stability_map.curves(pentagon, scales, bounds="smallgain,exact")
    assert len(cells) == 8
    # The certificate is below the exact margin, and cells lie on both sides of it.
    assert all(bounds["smallgain_tmax_s"] < bounds["exact_margin_s"])
    # 30 s are too short for the one convergence criterion (the pentagon settles at 36.8 s, and
    # must then stay under 1 m for 10 s): the cells under the curve are flown again, for 120 s.
    cells = stability_map.refly_unconverged(pentagon, cells, bounds, 120, threads=2,
                                            progress=False)
    assert stability_map.check_certified_inside(cells, bounds) == []
    assert (cells["converged_long"] == True).sum() >= 1  # noqa: E712 (an object column)
    certified = 0
    for _, b in bounds.iterrows():
        certified += ((cells["s"] == b["s"]) & (cells["T"] <= b["smallgain_tmax_s"])).sum()
    assert certified >= 3
    # The twin: beyond the exact margin the flights do not converge, so the check can fail.
    beyond = cells[cells["T"] == 0.6]
    assert not beyond["converged"].any()
    shifted = bounds.copy()
    shifted["smallgain_tmax_s"] = 0.7  # a "certificate" past the margin is caught
    assert stability_map.check_certified_inside(cells, shifted)
    # And the longer flight is what passes the cells under the curve: without it they fail.
    assert stability_map.check_certified_inside(cells.drop(columns="converged_long"), bounds)
    stability_map.draw(cells, bounds, str(tmp_path / "map.png"), "test")
    assert (tmp_path / "map.png").stat().st_size > 1000
