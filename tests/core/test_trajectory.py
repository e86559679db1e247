"""Flights: explicit legs, no leg inside the safe-flying zone, battery cuts, Table 7 relations."""

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from ovp_planner.core.drones import drone_preset
from ovp_planner.core.errors import InputError
from ovp_planner.core.flights.trajectory import FlightOptions, build_flights, interpolated_images
from ovp_planner.core.site.build import SiteInputs, build_site
from ovp_planner.core.site.options import SiteOptions
from ovp_planner.core.site.routing import LAND, TAKEOFF, VIEW, RouteError, buildings_only, connect
from ovp_planner.core.site.sources import Footprints

from .property_runs import examples
from .small_site import random_views_and_takeoff, small_site


def _legs_clear(zone, f):
    """Every leg clear of the zone, the two vertical ground legs clear of the buildings."""
    p = f.path
    inner = zone.segments_clear(p[1:-2], p[2:-1])
    ground = buildings_only(zone).segments_clear(p[[0, -2]], p[[1, -1]])
    vertical = np.allclose(p[0, :2], p[1, :2]) and np.allclose(p[-2, :2], p[-1, :2])
    return bool(inner.all() and ground.all() and vertical)


def test_table7_relations():
    # Zone 1 of the paper's Table 7: 94,757 m at 5 m/s with a photo every 3 s.
    length, speed, interval = 94_757.0, 5.0, 3.0
    assert length / speed / 60 == pytest.approx(316, abs=0.5)
    assert int(interpolated_images(length, speed, interval)) == pytest.approx(6320, rel=0.001)
    # per leg the count is floored: 15 m legs give one photo each
    assert interpolated_images(np.full(10, 15.0), 5.0, 3.0).sum() == 10


@pytest.fixture(scope="module")
def site_views():
    site = small_site()
    from ovp_planner.core.camera import camera_preset
    from ovp_planner.core.views.planning import ViewPlanOptions, plan_views

    plan = plan_views(site, ViewPlanOptions(camera=camera_preset("P1"), distance=25.0, seed=1))
    return site, plan.views.position


def test_flights_on_a_small_site(site_views):
    site, pos = site_views
    takeoff = np.array([-20.0, -20.0, site.model.ground.z[0, 0]]) + [site.model.buildings[0].footprint.bounds[0], site.model.buildings[0].footprint.bounds[1], 0]
    drone = drone_preset("P4RTK").with_(endurance_min=8.0, reserve_min=2.0)
    order = np.arange(len(pos))
    flights = build_flights(pos, order, takeoff, site.zone, drone)
    assert len(flights) >= 2  # 6 usable minutes cannot hold them all
    seen = np.concatenate([f.view_ids for f in flights])
    np.testing.assert_array_equal(seen, order)  # every view once, in tour order
    for f in flights:
        assert f.kind[0] == TAKEOFF and f.kind[-1] == LAND
        np.testing.assert_allclose(f.path[0], takeoff)
        np.testing.assert_allclose(f.path[-1], takeoff)
        assert _legs_clear(site.zone, f)
        assert f.time_s <= drone.usable_s + 1e-9
        assert f.stats["view_images"] == int(np.sum(f.kind == VIEW))
        assert f.stats["recorded_images"] == f.stats["view_images"] + f.stats["interpolated_images"]


def test_blocked_leg_gets_a_detour_over_or_round(site_views):
    site, _ = site_views
    b = site.model.buildings[0]
    x0, y0, x1, y1 = b.footprint.bounds
    g = site.model.ground.z[0, 0]
    a = np.array([x0 - 10, (y0 + 5), g + 12])
    c = np.array([x1 + 10, (y0 + 5), g + 12])  # the other side of the L, same height
    takeoff = np.array([x0 - 20, y0 - 20, g])
    [f] = build_flights(np.array([a, c]), np.array([0, 1]), takeoff, site.zone, drone_preset("P4RTK"))
    assert "detour" in set(f.kind)
    assert _legs_clear(site.zone, f)
    # the leg is the shorter of up-and-over (connect) and round the L at the views' height
    over = np.vstack([a[None], connect(site.zone, a, c)[0], c[None]])
    i, j = np.flatnonzero(f.view >= 0)[[0, -1]]
    flown = f.path[i:j + 1]
    assert over[:, 2].max() > b.top + site.zone.margin_v
    assert np.linalg.norm(np.diff(flown, axis=0), axis=1).sum() <= np.linalg.norm(np.diff(over, axis=0), axis=1).sum()


def test_waypoint_limit_counts_detours(site_views):
    site, pos = site_views
    b = site.model.buildings[0]
    x0, y0 = b.footprint.bounds[:2]
    takeoff = np.array([x0 - 20, y0 - 20, site.model.ground.z[0, 0]])
    drone = drone_preset("M300")
    rng = np.random.default_rng(5)
    order = rng.permutation(len(pos))  # a random order: many legs cross the buildings
    free = build_flights(pos, order, takeoff, site.zone, drone)
    assert sum(int(np.sum(f.kind == "detour")) for f in free) > 0
    limit = 25
    flights = build_flights(pos, order, takeoff, site.zone, drone, FlightOptions(max_waypoints=limit))
    assert len(flights) > len(free)
    assert max(len(f.path) for f in flights) <= limit
    assert max(len(f.path) for f in flights) >= limit - 6  # filled, not cut at random
    np.testing.assert_array_equal(np.concatenate([f.view_ids for f in flights]), order)
    with pytest.raises(InputError, match="more than the 4 waypoints"):
        build_flights(pos, order, takeoff, site.zone, drone, FlightOptions(max_waypoints=4))


def test_bad_inputs(site_views):
    site, pos = site_views
    b = site.model.buildings[0]
    x0, y0 = b.footprint.bounds[:2]
    g = site.model.ground.z[0, 0]
    ok_takeoff = np.array([x0 - 20, y0 - 20, g])
    with pytest.raises(InputError, match="endurance too short"):
        build_flights(pos, np.arange(len(pos)), ok_takeoff, site.zone, drone_preset("P4RTK").with_(endurance_min=0.3, reserve_min=0.1))
    with pytest.raises(InputError, match="speed 30.0 m/s is outside"):
        build_flights(pos, np.arange(3), ok_takeoff, site.zone, drone_preset("P4RTK"), FlightOptions(speed=30.0))
    inside = np.array([x0 + 5, y0 + 5, g])
    with pytest.raises(RouteError, match="take-off point is inside or under"):
        build_flights(pos, np.arange(3), inside, site.zone, drone_preset("P4RTK"))


_RAN: list = []


@settings(max_examples=examples(200), suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large])
@given(
    boxes=st.lists(st.tuples(st.floats(0, 150), st.floats(0, 150), st.floats(6, 30), st.floats(6, 30), st.floats(4, 60)),
                   min_size=1, max_size=6),
    seed=st.integers(0, 2**16),
)
def test_no_leg_inside_the_safe_zone_on_random_sites(boxes, seed):
    polys = [shapely.box(500000 + x, 5000000 + y, 500000 + x + w, 5000000 + y + h) for x, y, w, h, _ in boxes]
    fp = Footprints(np.array(polys, dtype=object), [str(i) for i in range(len(polys))],
                    {"height": [b[4] for b in boxes]}, "EPSG:32633", "random")
    site = build_site(SiteInputs(footprints=fp), SiteOptions(ground_elevation=0.0, margin=4.0, min_agl=6.0))
    zone = site.zone
    rng = np.random.default_rng(seed)
    # take-off: open ground outside every dilated footprint
    views, takeoff = random_views_and_takeoff(site, rng)
    _RAN.append(1)
    # box sites have no overhangs, so every detour must succeed (no RouteError)
    flights = build_flights(views, rng.permutation(len(views)), takeoff, zone, drone_preset("M300"))
    assert sorted(np.concatenate([f.view_ids for f in flights])) == list(range(len(views)))
    for f in flights:
        assert _legs_clear(zone, f)


def test_the_property_test_really_ran():
    assert len(_RAN) >= examples(200)


def test_takeoff_choice_and_validation(site_views):
    from ovp_planner.core.flights.trajectory import choose_takeoff, validate_takeoff

    site, pos = site_views
    area = site.model.extent
    t = choose_takeoff(site.zone, area, pos[:, :2])
    # open ground: outside every dilated footprint
    fps = shapely.union_all([b.footprint for b in site.model.buildings]).buffer(site.zone.margin)
    assert not fps.contains(shapely.Point(t[:2]))
    assert t[2] == pytest.approx(site.model.ground.height_at([t[0]], [t[1]])[0])
    b = site.model.buildings[0]
    c = np.array(b.footprint.representative_point().coords[0])
    with pytest.raises(InputError, match="inside, under or next to a building"):
        validate_takeoff(site.zone, area, c)
    with pytest.raises(InputError, match="outside the site"):
        validate_takeoff(site.zone, area, c + 5000)
    np.testing.assert_allclose(validate_takeoff(site.zone, area, t[:2]), t)
