"""Round a tall building instead of over it (issue 24, flight time): a flight from the take-off
point to a view low on the far side of a tower, or a leg between two views on opposite sides,
goes round the tower at the view's height when that is shorter than the climb over it.

On the generated 237 m tower flown by an M3E at 27.5 m this cut the planned flights from
23.0 km in 98 min to 17.2 km in 76 min (the same 1,286 photos).
"""

from __future__ import annotations

import numpy as np
import pytest
import shapely
from ovp_planner.core.drones import drone_preset
from ovp_planner.core.flights.trajectory import build_flights
from ovp_planner.core.site.build import SiteInputs, build_site
from ovp_planner.core.site.options import SiteOptions
from ovp_planner.core.site.routing import FlightArea, buildings_only, connect, route_around
from ovp_planner.core.site.sources import Footprints

TOP = 120.0


def _tower_site(extra=()):
    polys = [shapely.box(-10, -10, 10, 10), *[p for p, _ in extra]]
    heights = [TOP, *[h for _, h in extra]]
    fp = Footprints(np.array(polys, dtype=object), [f"b{k}" for k in range(len(polys))], {"height": heights},
                    "EPSG:32633")
    return build_site(SiteInputs(footprints=fp), SiteOptions(margin=5.0, min_agl=5.0))


def _length(path):
    return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())


def _legs_clear(zone, path):
    inner = zone.segments_clear(path[1:-2], path[2:-1])
    ground = buildings_only(zone).segments_clear(path[[0, -2]], path[[1, -1]])
    return bool(inner.all() and ground.all())


@pytest.fixture(scope="module")
def tower():
    return _tower_site()


def test_views_low_round_a_tower_are_flown_round_it(tower):
    zone = tower.zone
    # four views at 20-30 m, one on each side, flown south, north, east, west: the take-off to the
    # first and every leg between opposite sides meet the tower
    views = np.array([[0.0, -25.0, 20.0], [0.0, 25.0, 30.0], [25.0, 0.0, 20.0], [-25.0, 0.0, 25.0]])
    takeoff = np.array([0.0, -60.0, 0.0])
    [f] = build_flights(views, np.arange(4), takeoff, zone, drone_preset("M3E"))
    assert f.view_ids.tolist() == [0, 1, 2, 3]
    assert _legs_clear(zone, f.path)
    # never over the tower: no higher than the highest view
    assert f.path[:, 2].max() == pytest.approx(30.0)
    # and shorter than the climb over it: the leg south -> north as flown against up and over
    over = np.vstack([views[0][None], connect(zone, views[0], views[1])[0], views[1][None]])
    assert over[:, 2].max() > TOP
    i, j = np.flatnonzero(f.view >= 0)[:2]
    flown = f.path[i:j + 1]
    assert _length(flown) < 0.8 * _length(over)


def test_a_view_above_the_tower_is_still_flown_over(tower):
    zone = tower.zone
    # a view above the roof: going round at its height is going over
    views = np.array([[0.0, 0.0, TOP + 30.0], [0.0, 25.0, 30.0]])
    [f] = build_flights(views, np.arange(2), np.array([0.0, -60.0, 0.0]), tower.zone, drone_preset("M3E"))
    assert _legs_clear(zone, f.path)
    assert f.path[:, 2].max() >= TOP + 30.0


def test_route_around_names_none_where_the_way_round_is_closed():
    # a wall of tall buildings across the whole flight area: no way round, so the caller climbs
    # over
    wall = [(shapely.box(-400, 40, 400, 45), 80.0)]
    site = _tower_site(wall)
    zone = site.zone
    # the local frame's origin is the footprints' centre: the tower's centre is elsewhere
    x0, y0, x1, y1 = site.model.buildings[0].footprint.bounds
    c = np.array([(x0 + x1) / 2, (y0 + y1) / 2, 0.0])
    area = FlightArea(shapely.box(c[0] - 150, c[1] - 100, c[0] + 150, c[1] + 100))
    a, b = c + [0.0, -30.0, 0.0], c + [0.0, 80.0, 0.0]
    assert route_around(zone, area, a, b, 20.0) is None
    # without the area it goes round the wall's end, 400 m away, inside the flyable area
    far = route_around(zone, None, a, b, 20.0)
    assert far is not None and np.abs(far[:, 0] - c[0]).max() > 400
    # above the wall's top but below the tower's: round the tower, over the wall
    assert len(route_around(zone, area, a, b, 100.0)) > 0
    # above everything the plan line is straight
    assert route_around(zone, area, a, b, TOP + 10.0).shape == (0, 3)
    # and a flight across the wall in that area still goes over it, clear of both
    views = c + np.array([[0.0, -25.0, 20.0], [0.0, 80.0, 20.0]])
    [f] = build_flights(views, np.arange(2), c + [30.0, -60.0, 0.0], zone, drone_preset("M3E"), area=area)
    assert _legs_clear(zone, f.path)
    assert f.path[:, 2].max() > 80.0
