"""Initial views, visibility, optimisation and the view-planning pipeline."""

import math

import numpy as np
import pytest
from ovp_planner.core.camera import Camera, camera_preset
from ovp_planner.core.errors import InputError, option_flag
from ovp_planner.core.views.optimize import optimize_views
from ovp_planner.core.views.planning import ViewPlanOptions, plan_views
from ovp_planner.core.views.reconstructability import ReconParams, point_h, removal_loss
from ovp_planner.core.views.sampling import ROOF, SurfacePoints, model_points
from ovp_planner.core.views.viewpoints import Views, camera_axes, initial_views, orientation
from ovp_planner.core.views.visibility import Occluder, compute_visibility

from .small_site import small_site


@pytest.fixture(scope="module")
def site():
    return small_site()


@pytest.fixture(scope="module")
def plan(site):
    return plan_views(site, ViewPlanOptions(camera=camera_preset("P1"), distance=25.0, seed=1))


def test_orientation_and_axes_agree():
    rng = np.random.default_rng(0)
    d = rng.normal(size=(200, 3))
    d /= np.linalg.norm(d, axis=1)[:, None]
    h, p = orientation(d)
    fwd, right, up = camera_axes(h, p)
    np.testing.assert_allclose(fwd, d, atol=1e-12)
    np.testing.assert_allclose(np.einsum("ij,ij->i", right, fwd), 0, atol=1e-12)
    assert np.all(np.abs(right[:, 2]) < 1e-12)  # zero roll: the image's x axis is level
    assert np.all(up[:, 2] >= -1e-12)
    # north is 0, east 90
    assert orientation(np.array([[0, 1.0, 0], [1.0, 0, 0], [0, 0, -1.0]]))[0].tolist() == [0.0, 90.0, 0.0]


def test_initial_views_are_valid(site):
    cam = camera_preset("P1")
    pts = model_points(site.model, 4.0, np.random.default_rng(0))
    occ = Occluder(site.model.vertices, site.model.faces)
    v = initial_views(pts, site.zone, cam, 25.0, occ.occluded)
    assert len(v) + v.stats["dropped"] == len(pts) and len(v) > 0.9 * len(pts)
    assert not site.zone.contains(v.position).any()
    assert np.all((v.pitch_deg >= -90 - 1e-9) & (v.pitch_deg <= 30 + 1e-9))
    # a view looks at its own model point, from the normal's side, with a clear line of sight
    s = pts.points[v.target]
    to_pt = s - v.position
    np.testing.assert_allclose(to_pt / np.linalg.norm(to_pt, axis=1)[:, None], v.direction, atol=1e-9)
    assert np.all(np.einsum("ij,ij->i", -v.direction, pts.normals[v.target]) > 0)
    assert not occ.occluded(s, v.position).any()
    # eq. 4-5 where nothing is in the way: a roof point gets a nadir view 25 m above it
    placed = v.stats["as_placed"]
    assert placed > 0.5 * len(v)
    roof = pts.surface[v.target] == ROOF
    nadir = roof & (v.pitch_deg < -89.99)
    np.testing.assert_allclose(v.position[nadir] - s[nadir], np.tile([0, 0, 25.0], (nadir.sum(), 1)), atol=1e-6)


def test_views_are_moved_out_of_the_safe_zone(site):
    # A low facade point: its eq. 4 view is 1 m above ground, below min AGL; it must rise.
    cam = camera_preset("P1")
    p = np.array([[-0.0001 + site.model.buildings[0].footprint.bounds[0], 5.0, site.model.ground.z[0, 0] + 1.0]])
    pts = SurfacePoints(p, np.array([[-1.0, 0, 0]]), np.zeros(1, int), np.zeros(1, int), np.ones(1, np.int8))
    v = initial_views(pts, site.zone, cam, 25.0)
    assert len(v) == 1 and v.stats["rotated"] == 1
    assert v.position[0, 2] - site.model.ground.z[0, 0] >= site.zone.min_agl
    assert v.pitch_deg[0] < 0  # looks down at the point
    # A downward normal (under a bridge) needs the gimbal to look up 90 degrees: not with a P1.
    pts2 = SurfacePoints(p + [[-5, 0, 10]], np.array([[0, 0, -1.0]]), np.zeros(1, int), np.zeros(1, int), np.ones(1, np.int8))
    v2 = initial_views(pts2, site.zone, cam, 25.0)
    assert len(v2) == 0 or v2.pitch_deg[0] <= 30 + 1e-9


def _one_view(pos, heading, pitch):
    pos = np.atleast_2d(np.asarray(pos, float))
    fwd, _, _ = camera_axes(np.array([heading], float), np.array([pitch], float))
    return Views(pos, fwd, np.array([heading], float), np.array([pitch], float), np.array([-1]))


def test_visibility_rules(site):
    cam = camera_preset("P1")
    L = site.model.buildings[0]  # the L, 20 m tall: x 0..30 (arm x 0..10 up to y 25)
    x0, y0 = L.footprint.bounds[:2]
    g = site.model.ground.z[0, 0]
    at = lambda x, y, z: [x0 + x, y0 + y, g + z]  # noqa: E731
    pts = SurfacePoints(
        np.array([at(0, 12, 10), at(0, 15, 10), at(5, 12, 20), at(0, 40, 10), at(22, 23, 5)]),
        np.array([[-1.0, 0, 0], [0, 1.0, 0], [0, 0, 1.0], [-1.0, 0, 0], [-1.0, 0, 0]]),
        np.zeros(5, int), np.zeros(5, int), np.ones(5, np.int8),
    )
    # a camera 20 m west of the L's west wall, looking east, level
    v = _one_view(at(-20, 15, 10), 90.0, 0.0)
    occ = Occluder(site.model.vertices, site.model.faces)
    vis = compute_visibility(v, pts, cam, 50.0, occ)
    seen = set(vis.pair_point().tolist())
    assert 0 in seen            # facing wall, in the image
    assert 1 not in seen        # normal at 90 degrees to the ray (> 85)
    assert 2 not in seen        # the roof: outside the vertical FOV from 10 m below it
    assert 3 not in seen        # 25 m off to the side at 20 m: outside the horizontal FOV
    assert 4 not in seen        # the box's west wall, behind the L's arm: occluded
    assert compute_visibility(v, pts, cam, 15.0, occ).nnz == 0  # beyond d_max
    open_air = set(compute_visibility(v, pts, cam, 50.0, None).pair_point().tolist())
    assert open_air == {0, 4}   # without occlusion the hidden wall shows
    i = int(np.nonzero(vis.pair_point() == 0)[0][0])
    assert vis.dist[i] == pytest.approx(np.hypot(20, 3), rel=1e-6)


def test_embree_and_numpy_engines_agree(site):
    rng = np.random.default_rng(2)
    a = rng.uniform([-20, -20, 0], [60, 60, 40], (3000, 3))
    b = rng.uniform([-20, -20, 0], [60, 60, 40], (3000, 3))
    e = Occluder(site.model.vertices, site.model.faces, engine="embree").occluded(a, b)
    n = Occluder(site.model.vertices, site.model.faces, engine="numpy").occluded(a, b)
    assert e.mean() > 0.1 and np.mean(e == n) > 0.999


def test_numba_and_numpy_visibility_agree(site, plan, monkeypatch):
    """The jitted frustum search (cells under each view's pyramid), ray starts and CSR build
    give the very pairs of the numpy path."""
    import ovp_planner.core.views.visibility as vmod

    if vmod._frustum_pairs is None:
        pytest.skip("numba missing: only the numpy path exists")
    occ = Occluder(site.model.vertices, site.model.faces)
    args = (plan.initial, plan.constraint, camera_preset("P1"), plan.params.d_max, occ, plan.params.max_normal_angle)
    got = compute_visibility(*args)
    for name in ("_frustum_pairs", "_pairs_to_csr", "_ray_starts"):
        monkeypatch.setattr(vmod, name, None)
    want = compute_visibility(*args)
    assert got.nnz == want.nnz > 1000
    np.testing.assert_array_equal(got.indptr, want.indptr)
    np.testing.assert_array_equal(got.view, want.view)
    np.testing.assert_allclose(got.dist, want.dist, rtol=1e-6)
    np.testing.assert_allclose(got.ray, want.ray, atol=1e-6)
    np.testing.assert_allclose(got.cos_normal, want.cos_normal, atol=1e-6)


def test_step1_views_are_all_needed(site, plan):
    """Removing any single view that step 1 kept drops some constraint point to h <= t_h."""
    res = plan.result
    vis = compute_visibility(plan.initial, plan.constraint, camera_preset("P1"), plan.params.d_max,
                             Occluder(site.model.vertices, site.model.faces), plan.params.max_normal_angle)
    h1 = point_h(vis, res.step1, plan.params)
    guard = ~res.excluded
    assert np.all(h1[guard] > plan.params.t_h)
    kept = np.nonzero(res.step1)[0]
    rng = np.random.default_rng(0)
    for v in rng.choice(kept, size=min(40, len(kept)), replace=False):
        pid, loss = removal_loss(vis, int(v), res.step1, plan.params)
        assert np.any(guard[pid] & (h1[pid] - loss <= plan.params.t_h)), f"view {v} was redundant"


def test_step2_raises_H_and_keeps_constraints(plan):
    res = plan.result
    guard = ~res.excluded
    assert np.all(res.h[guard] > plan.params.t_h)
    # a substitution keeps the count; the rounds of step 1 after it only remove views
    assert res.stats["views"] == int(res.active.sum()) <= int(res.step1.sum())
    assert res.stats["views"] == int(res.step1.sum()) - res.stats["removed_in_rounds"] - res.stats["reseed_removed"]
    assert res.stats["H_gain"] >= 0
    assert res.stats["excluded_points"] == int(res.excluded.sum())


def test_rounds_remove_views_the_single_pass_keeps(site, plan):
    """Step 1 again after step 2 (OptimizeOptions.rounds) ends with fewer views than the paper's
    single pass, every constraint point still above t_h, and step 2 last (its views substituted)."""
    from ovp_planner.core.views.optimize import OptimizeOptions

    vis = compute_visibility(plan.initial, plan.constraint, camera_preset("P1"), plan.params.d_max,
                             Occluder(site.model.vertices, site.model.faces), plan.params.max_normal_angle)
    pos, dirs = plan.initial.position, plan.initial.direction
    one = optimize_views(vis, plan.params, pos, dirs, OptimizeOptions(rounds=0, reseed_rounds=0))
    more = optimize_views(vis, plan.params, pos, dirs, OptimizeOptions(rounds=3, reseed_rounds=0))
    np.testing.assert_array_equal(one.step1, more.step1)
    assert more.stats["rounds"] >= 1 and more.stats["removed_in_rounds"] > 0
    assert more.active.sum() < one.active.sum() == one.step1.sum()
    h = point_h(vis, more.active, plan.params)
    guard = ~more.excluded
    np.testing.assert_allclose(h, more.h, atol=1e-6)
    assert np.all(h[guard] > plan.params.t_h)


def test_reseed_rounds_end_with_fewer_views_every_point_kept(site, plan):
    """After the rounds, dropping every third view and adding views again where the points fall
    short (OptimizeOptions.reseed_rounds) ends with fewer views, every constraint point above
    its floor, h as recomputed from the views, and the evaluation points' level I held."""
    from ovp_planner.core.views.optimize import OptimizeOptions, point_floor

    occ = Occluder(site.model.vertices, site.model.faces)
    vis = compute_visibility(plan.initial, plan.constraint, camera_preset("P1"), plan.params.d_max, occ,
                             plan.params.max_normal_angle)
    pos, dirs = plan.initial.position, plan.initial.direction
    plain = optimize_views(vis, plan.params, pos, dirs, OptimizeOptions(reseed_rounds=0))
    again = optimize_views(vis, plan.params, pos, dirs, OptimizeOptions(reseed_rounds=2))
    assert again.stats["reseed_removed"] > 0
    assert again.active.sum() == plain.active.sum() - again.stats["reseed_removed"]
    h = point_h(vis, again.active, plan.params)
    np.testing.assert_allclose(h, again.h, atol=1e-6)
    guard = ~again.excluded
    floor = point_floor(again.h_initial, plan.params.t_h, OptimizeOptions().keep_below)
    assert np.all(h[guard] > floor[guard])
    # on the independent evaluation points: within a point of level I of the plain result
    ev = [compute_visibility(plan.initial.subset(np.flatnonzero(r.active)), plan.evaluation, camera_preset("P1"),
                             plan.params.d_max, occ, plan.params.max_normal_angle) for r in (plain, again)]
    level_i = [float(np.mean(point_h(v, None, plan.params) > plan.params.t_h)) for v in ev]
    assert level_i[1] > level_i[0] - 0.01


def test_plan_report_and_levels(plan):
    r = plan.report
    assert r["counts"]["views"] == len(plan.views) < r["counts"]["initial_views"]
    for key in ("levels", "levels_constraint"):
        assert sum(r[key][lv]["count"] for lv in ("I", "II", "III", "IV", "V", "VI")) == r[key]["total"]
    assert set(r["levels_by_surface"]) == {"roof", "facade", "ground"}
    assert r["levels"]["I"]["percent"] > 90
    assert r["d_max_m"] == 50.0 and r["t_h"] == 3.0
    assert {"sampling", "visibility", "optimize", "evaluate"} <= set(r["timings_s"])


@pytest.mark.slow
def test_deterministic(site, plan):
    again = plan_views(site, ViewPlanOptions(camera=camera_preset("P1"), distance=25.0, seed=1))
    np.testing.assert_array_equal(again.views.position, plan.views.position)
    other = plan_views(site, ViewPlanOptions(camera=camera_preset("P1"), distance=25.0, seed=2))
    assert not np.array_equal(other.views.position, plan.views.position)


def test_optimizer_on_a_hand_made_case():
    # Three views see one point: with t_h between the h of two and three views, none can go.
    ray = np.array([[0, 0, 1.0], [math.sin(0.35), 0, math.cos(0.35)], [-math.sin(0.35), 0, math.cos(0.35)]])
    from ovp_planner.core.views.reconstructability import Visibility

    vis = Visibility.from_pairs(3, 1, [0, 0, 0], [0, 1, 2], ray, [10.0, 10.0, 10.0], ray[:, 2])
    params = ReconParams(d_max=40.0, t_h=1.0)
    h = point_h(vis, None, params)[0]
    assert 1.0 < h
    res = optimize_views(vis, params, np.zeros((3, 3)), np.tile([0, 0, -1.0], (3, 1)))
    pair = ReconParams(d_max=40.0, t_h=h * 0.5)
    res2 = optimize_views(vis, pair, np.zeros((3, 3)), np.tile([0, 0, -1.0], (3, 1)))
    assert res.active.sum() >= 2 and res2.active.sum() <= res.active.sum()


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        ({"overlap": 1.2}, "overlap must be in \\(0, 1\\)"),
        ({"overlap": 0.0}, "overlap must be in \\(0, 1\\)"),
        ({"distance": 2.0}, "inside the safe-flying zone"),
        ({"distance": 25.0, "max_memory_gb": 1e-6}, "memory_budget 1e-06 GB is too small"),
    ],
)
def test_bad_plan_inputs(site, kwargs, match):
    with pytest.raises(InputError, match=match) as err:
        plan_views(site, ViewPlanOptions(camera=camera_preset("P1"), **{"distance": 25.0, **kwargs}))
    if "max_memory_gb" in kwargs:
        # the option by name, rendered by each front-end as its own (--memory-budget, MEMORY_BUDGET)
        assert err.value.param == "memory_budget"
        assert "give a larger --memory-budget" in err.value.render(option_flag)


def test_zero_focal_length():
    with pytest.raises(InputError, match="focal length must be > 0"):
        Camera.custom(0.0, sensor_mm=(36, 24), image_px=(6000, 4000))
