"""The sweep over the parts' borders (issue 24, fewer photos): after the parts of a site merge,
step 1 runs once more over the views near their borders.

A part guards only its own constraint points and chooses only among its own views, so along a
border both parts keep views for the points there; the sweep removes those that the other part's
views make redundant, and every constraint point keeps what the parts promised it.
"""

from __future__ import annotations

import dataclasses

import numpy as np
import pytest
from ovp_planner.core.camera import camera_preset
from ovp_planner.core.views.optimize import OptimizeOptions, point_floor
from ovp_planner.core.views.planning import ViewPlanOptions, plan_views, prepare_views
from ovp_planner.core.views.reconstructability import point_h
from ovp_planner.core.views.visibility import Occluder, compute_visibility

from .small_site import small_site


def _plans():
    site = small_site()
    opts = ViewPlanOptions(camera=camera_preset("M3E"), gsd=0.01, seed=3)
    prep = prepare_views(site, opts)
    # parts of about a third of the site's visibility each: the small site planned in pieces
    split = dataclasses.replace(opts, part_pairs=max(1, prep.est_pairs // 3))
    swept = plan_views(site, split, prepared=prep)
    plain = plan_views(site, dataclasses.replace(split, optimize=OptimizeOptions(border_sweep=False)), prepared=prep)
    return site, prep, swept, plain


@pytest.fixture(scope="module")
def plans():
    return _plans()


def test_the_sweep_removes_views_the_neighbour_parts_make_redundant(plans):
    site, prep, swept, plain = plans
    assert len(swept.parts) >= 2
    stats = swept.report["optimize"]
    assert stats["border_removed"] > 0
    assert stats["border_removable"] >= stats["border_removed"]
    # the same parts and the same choices up to the merge: the sweep only removes
    assert len(swept.views) == len(plain.views) - stats["border_removed"]
    kept = {tuple(np.round(p, 6)) for p in swept.views.position}
    assert kept < {tuple(np.round(p, 6)) for p in plain.views.position}
    assert "border_removed" not in plain.report["optimize"]
    assert "border_sweep" in swept.report["timings_s"]


def test_every_constraint_point_keeps_its_floor_under_the_swept_views(plans):
    site, prep, swept, plain = plans
    p = swept.params
    occ = Occluder(site.model.vertices, site.model.faces)
    h = {}
    for name, plan in (("swept", swept), ("plain", plain)):
        vis = compute_visibility(plan.views, plan.constraint, camera_preset("M3E"), p.d_max, occ,
                                 p.max_normal_angle)
        h[name] = point_h(vis, None, p)
    floor = point_floor(swept.result.h_initial, p.t_h, OptimizeOptions().keep_below)
    guarded = ~swept.result.excluded
    held = h["plain"] > floor  # what the merged parts gave: the promise the sweep keeps
    assert held[guarded].mean() > 0.99
    assert np.all(h["swept"][guarded & held] > floor[guarded & held])
    # and the plan's own h of the constraint points is the site-wide h under its views
    np.testing.assert_allclose(swept.result.h[guarded & held], h["swept"][guarded & held], rtol=1e-4, atol=1e-6)


def test_a_plan_in_one_part_has_no_sweep():
    site = small_site()
    plan = plan_views(site, ViewPlanOptions(camera=camera_preset("M3E"), gsd=0.01, seed=3))
    assert len(plan.parts) == 1
    assert "border_removed" not in plan.report["optimize"]
