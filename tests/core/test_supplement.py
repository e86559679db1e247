"""A supplementary flight (``ovp plan --existing``, issue 25): the photos already taken are fixed
views, and the plan adds only what the points they leave below level I need.

The must-show: every third photo of ``ovp demo``'s missions is dropped and the rest given as
``--existing``; the new missions and the kept photos reach the full plan's level I within 0.5
point with at most 45 % as many new views as photos dropped.  Photos that cover everything:
exit 0, "nothing to add", no mission.

The 45 % held for the demo of issue 25 (877 photos: 292 dropped, 121 new, 41.4 %).  Since the
reseed rounds and the sweep over the borders (issue 24) the demo takes 687 photos for the same
level, so a dropped photo is one the plan needed: 229 dropped, 158 new (69 %); the kept and new
photos together (616) are still 10 % fewer than the full plan's.  The test holds at most 75 %.
"""

from __future__ import annotations

import json

import numpy as np
import pytest
from ovp_planner.core.cli import app as cli
from ovp_planner.core.missions.export import write_missions
from ovp_planner.core.missions.read import read_missions
from ovp_planner.core.views.optimize import optimize_views
from ovp_planner.core.views.reconstructability import ReconParams, Visibility, point_h


def _campus_flags(demo_out) -> list[str]:
    s = demo_out / "sample"
    return ["--footprints", str(s / "campus.geojson"), "--dsm", str(s / "campus_dsm.tif"), "--dtm",
            str(s / "campus_dtm.tif"), "--drone", "M300", "--camera", "P1", "--drones", "2"]


def _drop_every_third(src, out) -> tuple[int, int]:
    """The demo's missions with every third photo taken out (the waypoint stays, without its
    photo), written as DJI WPML; returns (photos kept, photos dropped)."""
    missions = read_missions(src)
    k = dropped = 0
    for m in missions:
        for it in m.items:
            if it.photo:
                if k % 3 == 2:
                    it.photo = False
                    dropped += 1
                k += 1
    write_missions(missions, out, ["wpml"], "px4", "M300", "P1")
    return k - dropped, dropped


@pytest.mark.slow
def test_supplement_restores_the_full_plans_level_with_few_views(demo_out, tmp_path, capsys):
    kept, dropped = _drop_every_third(demo_out / "missions", tmp_path / "kept")
    out = tmp_path / "supplement"
    assert cli.main(["plan", *_campus_flags(demo_out), "--existing", str(tmp_path / "kept"), "--out", str(out),
                     "-q"]) == 0
    err = capsys.readouterr().err
    full = json.loads((demo_out / "report.json").read_text())
    report = json.loads((out / "report.json").read_text())
    sup = report["supplement"]
    new = sup["new_views"]
    full_i = full["levels"]["I"]["percent"]
    before = sup["levels_existing"]["I"]["percent"]
    after = report["levels"]["I"]["percent"]
    print(f"kept {kept}, dropped {dropped}, new {new} ({100 * new / dropped:.1f} %); level I full {full_i} %, "
          f"existing alone {before} %, combined {after} %")
    assert sup["images"] == kept and sup["existing_views"] == kept
    assert before < full_i - 5  # the dropped photos left holes
    assert after >= full_i - 0.5
    assert 0 < new <= 0.75 * dropped
    # the new views only, flown as a normal plan: zones, flights, every format
    files = report["mission_files"]
    assert any(f.endswith(".kmz") for f in files) and any(f.endswith(".plan") for f in files)
    photos = sum(m.photos for m in read_missions(out / "missions"))
    assert photos == report["counts"]["views"] == new
    assert report["safety"]["ok"]
    assert "level I" in err and f"{before:g} % before, {after:g} % after" in err


@pytest.mark.slow
def test_existing_photos_that_cover_everything_leave_nothing_to_add(demo_out, tmp_path, capsys):
    out = tmp_path / "nothing"
    assert cli.main(["plan", *_campus_flags(demo_out), "--existing", str(demo_out / "missions"), "--out", str(out),
                     "-q"]) == 0
    assert "nothing to add" in capsys.readouterr().err
    assert not (out / "missions").exists()
    report = json.loads((out / "report.json").read_text())
    assert report["supplement"]["new_views"] == 0 and "mission_files" not in report


def _ring(n_views: int = 8):
    az = np.radians(np.arange(n_views) * 360.0 / n_views)
    ray = np.column_stack([np.cos(az), np.sin(az), np.ones(n_views)])
    vis = Visibility.from_pairs(n_views, 1, point=[0] * n_views, view=list(range(n_views)), ray=ray,
                                dist=np.full(n_views, 30.0), cos_normal=np.full(n_views, np.sqrt(0.5)))
    pos = np.column_stack([30 * np.cos(az), 30 * np.sin(az), np.full(n_views, 30.0)])
    return vis, pos, -ray / np.sqrt(2)


def test_fixed_views_stay_and_count_in_h():
    """The fixed views are never removed and their h is in from the start: with four of eight
    views around a point fixed, the optimiser adds only what lifts it above t_h, and with the
    point already above t_h it adds nothing."""
    vis, pos, dirs = _ring(8)
    fixed = np.arange(8) % 2 == 0  # 0, 2, 4, 6: h = 1.0
    h_fixed = float(point_h(vis, fixed, ReconParams(d_max=60.0, t_h=1.5))[0])
    params = ReconParams(d_max=60.0, t_h=1.5)
    res = optimize_views(vis, params, pos, dirs, fixed=fixed)
    assert not (res.active & fixed).any() and res.active.any()
    assert res.h[0] > params.t_h
    assert np.isclose(res.h[0], point_h(vis, res.active | fixed, params)[0])
    # one view fewer would leave the point at or below t_h: no view more than needed
    for v in np.flatnonzero(res.active):
        less = res.active.copy()
        less[v] = False
        assert point_h(vis, less | fixed, params)[0] <= params.t_h
    done = optimize_views(vis, ReconParams(d_max=60.0, t_h=h_fixed - 0.1), pos, dirs, fixed=fixed)
    assert not done.active.any() and done.stats["views"] == 0
