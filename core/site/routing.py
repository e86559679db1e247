"""Routes through the flyable space of a site (paper section 3.4: collision-free legs).

The flyable space is the data extent less the margin, with its holes and channels, under the
ceiling and above every obstacle plus the margin.  A leg is the fastest of the straight leg, the
up-and-over detour (climb above the highest obstacle along the leg, cross, descend) and a route
through a :class:`FlightArea`: a plan polygon a flight must stay in, crossed by the shortest
path over its reflex corners (a visibility graph, searched with scipy's Dijkstra); each piece is
checked against the safe-flying zone.  Up-and-over detours are vertical, so they keep the plan
projection.

Both stages above use it: the initial views drop what no route reaches (:func:`reachable`,
:func:`reach_mask`), and the flights connect their legs (:func:`connect`, :func:`escape`).
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import shapely
from scipy.sparse.csgraph import dijkstra

from ..errors import InputError
from .grid import simplify_inward
from .safezone import SafeZone

__all__ = [
    "FlightArea",
    "RouteError",
    "connect",
    "escape",
    "reachable",
    "safe_height_over",
    "flyable_area",
    "same_part",
    "home_part",
    "reach_mask",
    "takeoff_parts",
    "column_clear",
    "buildings_only",
    "route_around",
]


#: what each point of a path is (a flight's ``kind``)
TAKEOFF, CLIMB, TRANSIT, DETOUR, VIEW, RETURN, LAND = "takeoff", "climb", "transit", "detour", "view", "return", "land"

#: a part of the flyable area (cut off by water, a channel) gets a take-off point of its own when
#: it holds at least this share of its zone's views; the views of smaller parts (islands, a
#: quay between two channels) are unreachable
MIN_PART_SHARE = 0.1

#: farthest (m) a flight goes sideways, at a view's height, from under an overhang (a bridge) to
#: open sky; a view with no open sky within it is not a view a flight can reach
ESCAPE_REACH = 60.0


_ESCAPE_STEP = 0.5


_ESCAPE_DIRECTIONS = 48


class RouteError(InputError):
    """No clear route between two points of a flight."""


class FlightArea:
    """A plan polygon a flight must stay in, with shortest routes through its interior.

    Parameters
    ----------
    polygon : shapely Polygon or MultiPolygon
        local plan metres
    inset : float
        route corners are taken this far (m) inside the polygon, so that routes along an edge
        stay strictly inside
    simplify : float
        the corners' outline is simplified within this distance (m), inward

    Notes
    -----
    A shortest route inside a polygon bends only at reflex corners, so the graph holds those
    (of the polygon shrunk by ``inset``), joined where the straight segment stays inside.  It is
    built on the first route asked for: ``O(k²)`` segment tests for ``k`` reflex corners.
    """

    def __init__(self, polygon, inset: float = 0.01, simplify: float = 0.5):
        if polygon is None or polygon.is_empty or polygon.geom_type not in ("Polygon", "MultiPolygon"):
            raise InputError("a flight area must be a polygon with area; check the zone polygons")
        self.polygon = polygon
        self.inset = float(inset)
        self.simplify = float(simplify)
        # covers() on the exact polygon, with a hair of tolerance for points computed onto its edge
        self._cover = polygon.buffer(1e-7, join_style="mitre")
        shapely.prepare(self._cover)
        self._nodes: np.ndarray | None = None
        self._graph: np.ndarray | None = None
        self._fine: FlightArea | None = None
        parts = shapely.get_parts(polygon)
        self._parts = shapely.STRtree(shapely.buffer(parts, 1e-7, join_style="mitre"))
        self.n_parts = len(parts)

    def part_of(self, points) -> np.ndarray:
        """``(n,) int``: the part of the area (``shapely.get_parts`` order) each plan point of
        ``points (n, 2+)`` lies in, -1 outside.  Two points of one part are joined by a route
        inside the area (:meth:`route`); points of two parts are not."""
        p = np.atleast_2d(np.asarray(points, dtype=float))
        out = np.full(len(p), -1, dtype=np.int64)
        if len(p):
            i, k = self._parts.query(shapely.points(p[:, :2]), predicate="intersects")
            out[i] = k
        return out

    def segments_inside(self, a, b) -> np.ndarray:
        """``(n,) bool``: which plan segments ``a -> b`` (``(n, 2+)`` each) stay inside."""
        a = np.atleast_2d(np.asarray(a, dtype=float))[:, :2]
        b = np.atleast_2d(np.asarray(b, dtype=float))[:, :2]
        if not len(a):
            return np.zeros(0, dtype=bool)
        return shapely.covers(self._cover, _plan_segments(a, b))

    def _build(self) -> None:
        inner = self.polygon.buffer(-self.inset, join_style="mitre")
        # arcs of buffered borders hold many reflex corners decimetres apart; a route along one
        # would be a string of waypoints too close for DJI: simplify inward first
        simple = simplify_inward(inner, self.simplify) if self.simplify > 0 else inner
        if not simple.is_empty:
            inner = simple
        nodes = []
        for part in shapely.get_parts(inner):
            part = shapely.geometry.polygon.orient(part, 1.0)  # interior on the left of every ring
            for ring in [part.exterior, *part.interiors]:
                c = np.asarray(ring.coords)[:-1, :2]
                if len(c) < 3:
                    continue
                e_in = c - np.roll(c, 1, axis=0)
                e_out = np.roll(c, -1, axis=0) - c
                turn = e_in[:, 0] * e_out[:, 1] - e_in[:, 1] * e_out[:, 0]
                nodes.append(c[turn < -1e-12])
        self._nodes = np.vstack(nodes) if nodes else np.zeros((0, 2))
        n = len(self._nodes)
        g = np.zeros((n, n))
        if n > 1:
            i, j = np.triu_indices(n, k=1)
            ok = self.segments_inside(self._nodes[i], self._nodes[j])
            d = np.maximum(np.hypot(*(self._nodes[j[ok]] - self._nodes[i[ok]]).T), 1e-12)
            g[i[ok], j[ok]] = d
            g[j[ok], i[ok]] = d
        self._graph = g

    def route(self, a, b) -> np.ndarray | None:
        """Plan corners ``(k, 2)`` strictly between ``a`` and ``b`` of the shortest route inside
        the area: empty when the straight segment stays inside, None when no route exists (the
        ends lie in different parts of the area, or outside it)."""
        a = np.asarray(a, dtype=float)[:2]
        b = np.asarray(b, dtype=float)[:2]
        if self.segments_inside(a, b)[0]:
            return np.zeros((0, 2))
        if self._graph is None:
            self._build()
        nodes, n = self._nodes, len(self._nodes)
        if n == 0:
            return self._exact_route(a, b)
        g = np.zeros((n + 2, n + 2))
        g[:n, :n] = self._graph
        for k, end in ((n, a), (n + 1, b)):
            ok = self.segments_inside(np.broadcast_to(end, nodes.shape), nodes)
            # zero means "no edge" to csgraph: an end on a corner is a hair away from it
            d = np.maximum(np.hypot(*(nodes[ok] - end).T), 1e-12)
            g[k, :n][ok] = d
            g[:n, k][ok] = d
        dist, pred = dijkstra(g, directed=False, indices=n, return_predecessors=True)
        if not np.isfinite(dist[n + 1]):
            return self._exact_route(a, b)
        out = []
        k = pred[n + 1]
        while k != n and k >= 0:
            out.append(nodes[k])
            k = pred[k]
        return np.array(out[::-1]).reshape(-1, 2)


    def _exact_route(self, a: np.ndarray, b: np.ndarray) -> np.ndarray | None:
        # the simplified outline can close a neck narrower than its tolerance: where both ends
        # lie in one part, route again on the exact outline (more corners, slower)
        if self.simplify > 0 and (pa := self.part_of(a)[0]) >= 0 and pa == self.part_of(b)[0]:
            if self._fine is None:
                self._fine = FlightArea(self.polygon, self.inset, 0.0)
            return self._fine.route(a, b)
        return None


def _plan_segments(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Shapely LineStrings for plan ends ``(n, 2)`` (a Point where both ends coincide)."""
    geoms = shapely.linestrings(np.stack([a, b], axis=1))
    same = np.all(np.abs(a - b) < 1e-12, axis=1)
    if same.any():
        geoms[same] = shapely.points(a[same])
    return geoms


def buildings_only(zone: SafeZone) -> SafeZone:
    """The zone without its minimum-height layer: what the take-off and landing legs must avoid.

    Built once per zone (it rebuilds the zone's trees) and kept on the zone.

    Parameters
    ----------
    zone : SafeZone

    Returns
    -------
    SafeZone
        a copy of ``zone`` with ``min_agl = 0``

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> zone = build_site(SiteInputs(footprints=fp)).zone
    >>> low = np.array([[30.0, 0.0, 2.0]])
    >>> zone.contains(low).tolist(), buildings_only(zone).contains(low).tolist()
    ([True], [False])
    """
    cached = zone.derived.get("buildings_only")
    if cached is None:
        cached = zone.derived["buildings_only"] = dataclasses.replace(zone, min_agl=0.0)
    return cached


def flyable_area(zone: SafeZone) -> FlightArea | None:
    """The zone's flyable area as a :class:`FlightArea` (built once, kept on the zone), or None.

    Parameters
    ----------
    zone : SafeZone

    Returns
    -------
    FlightArea or None
        None when the zone has no flyable area (flights may go anywhere)

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> zone = build_site(SiteInputs(footprints=fp)).zone
    >>> area = flyable_area(zone)
    >>> type(area).__name__, area.n_parts, area is flyable_area(zone)
    ('FlightArea', 1, True)
    """
    if getattr(zone, "flyable", None) is None:
        return None
    cached = zone.derived.get("flyable_area")
    if cached is None:
        cached = zone.derived["flyable_area"] = FlightArea(zone.flyable)
    return cached


def same_part(zone: SafeZone, origin, points) -> np.ndarray:
    """``(n,) bool``: which plan ``points (n, 2+)`` lie in the part of the flyable area that holds
    ``origin`` (a take-off point): those a route inside the area the data covers joins to it.
    All of them without a flyable area, or where ``origin`` or a point lies outside it (the
    zone's own checks report those).

    Parameters
    ----------
    zone : SafeZone
    origin : (2,) float
        the take-off point (local plan)
    points : (n, 2+) float
        local plan points

    Returns
    -------
    (n,) bool

    Examples
    --------
    A flight area in two halves, west and east of the building:

    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> halves = Footprints([shapely.box(-60, -30, -2, 30), shapely.box(2, -30, 60, 30)],
    ...                     ["west", "east"], {}, "EPSG:32633")
    >>> zone = build_site(SiteInputs(footprints=fp, flight_area=halves)).zone
    >>> same_part(zone, [-30.0, 0.0], [[-40.0, 10.0], [30.0, 0.0]]).tolist()
    [True, False]
    """
    p = np.atleast_2d(np.asarray(points, dtype=float))
    fly = flyable_area(zone)
    if fly is None or fly.n_parts < 2 or not len(p):
        return np.ones(len(p), dtype=bool)
    home = fly.part_of(np.asarray(origin, dtype=float)[None])[0]
    part = fly.part_of(p)
    return (home < 0) | (part < 0) | (part == home)


def takeoff_parts(zone: SafeZone, xy: np.ndarray) -> list[np.ndarray]:
    """The views (plan ``xy (n, 2)``) of one zone grouped by the take-off point they fly from:
    ``(n,) bool`` masks, largest first.  One group without a flyable area or where it is in one
    piece; else one per part of it that holds at least :data:`MIN_PART_SHARE` of the views (the
    largest part also takes the views outside the flyable area); views in smaller parts are in
    no group.

    Parameters
    ----------
    zone : SafeZone
    xy : (n, 2) float
        plan positions of the views (local)

    Returns
    -------
    list of (n,) bool

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> halves = Footprints([shapely.box(-60, -30, -2, 30), shapely.box(2, -30, 60, 30)],
    ...                     ["west", "east"], {}, "EPSG:32633")
    >>> zone = build_site(SiteInputs(footprints=fp, flight_area=halves)).zone
    >>> groups = takeoff_parts(zone, np.array([[30.0, 0.0], [40.0, 0.0], [-30.0, 0.0]]))
    >>> [g.tolist() for g in groups]
    [[True, True, False], [False, False, True]]
    >>> len(takeoff_parts(zone, np.array([[30.0, 0.0]] * 10 + [[-30.0, 0.0]])))
    1
    """
    xy = np.atleast_2d(np.asarray(xy, dtype=float))
    fly = flyable_area(zone)
    if fly is None or fly.n_parts < 2 or not len(xy):
        return [np.ones(len(xy), dtype=bool)]
    part = fly.part_of(xy)
    count = np.bincount(part[part >= 0], minlength=fly.n_parts)
    ranked = np.argsort(-count, kind="stable")
    keep = [int(p) for p in ranked if count[p] > 0 and (p == ranked[0] or count[p] >= MIN_PART_SHARE * len(xy))]
    groups = [part == p for p in keep]
    groups[0] |= part < 0
    return groups


def reach_mask(zone: SafeZone, xy: np.ndarray, owner: np.ndarray, takeoffs=None) -> np.ndarray:
    """``(n,) bool``: which views (plan ``xy (n, 2)``, in zones ``owner (n,) int``) a flight from
    their zone's take-off area can reach through the area the data covers.

    Where a gap in the data (water, a channel, a hole) splits the flyable area into parts, a
    zone takes off in each part that holds enough of its views (:func:`takeoff_parts`), and in
    the part of the user's take-off point (``takeoffs``: local plan ``(2,)`` points, one for all
    zones or one per zone), which is its take-off point there.  The views in its other parts
    are unreachable.

    Parameters
    ----------
    zone : SafeZone
    xy : (n, 2) float
        plan positions of the views (local)
    owner : (n,) int
        the flight zone of each view
    takeoffs : list of (2,) float, optional
        the user's take-off points, one for all zones or one per zone

    Returns
    -------
    (n,) bool

    Examples
    --------
    Ten views east of the gap and one west of it (under :data:`MIN_PART_SHARE` of them):

    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> halves = Footprints([shapely.box(-60, -30, -2, 30), shapely.box(2, -30, 60, 30)],
    ...                     ["west", "east"], {}, "EPSG:32633")
    >>> zone = build_site(SiteInputs(footprints=fp, flight_area=halves)).zone
    >>> xy = np.array([[30.0, 0.0]] * 10 + [[-30.0, 0.0]])
    >>> int(reach_mask(zone, xy, np.zeros(11, dtype=int)).sum())
    10
    >>> int(reach_mask(zone, xy, np.zeros(11, dtype=int), takeoffs=[(-40.0, 0.0)]).sum())
    11
    """
    xy = np.atleast_2d(np.asarray(xy, dtype=float))
    ok = np.ones(len(xy), dtype=bool)
    fly = flyable_area(zone)
    if fly is None or fly.n_parts < 2 or not len(xy):
        return ok
    part = fly.part_of(xy)
    owner = np.asarray(owner, dtype=np.int64)
    for z in np.unique(owner):
        idx = np.flatnonzero(owner == z)
        ok[idx] = False
        for g in takeoff_parts(zone, xy[idx]):
            ok[idx[g]] = True
        if takeoffs:
            t = np.asarray(takeoffs[0] if len(takeoffs) == 1 else takeoffs[min(int(z), len(takeoffs) - 1)], dtype=float)
            home = fly.part_of(t[None, :2])[0]
            ok[idx] |= (part[idx] < 0) | (part[idx] == home) | (home < 0)
    return ok


def home_part(zone: SafeZone, points):
    """The part of the flyable area (a polygon) that holds most of the plan ``points (n, 2+)``,
    or the whole flyable area (None without one): where a flight over them takes off.

    Parameters
    ----------
    zone : SafeZone
    points : (n, 2+) float
        local plan points

    Returns
    -------
    shapely.Polygon, shapely.MultiPolygon or None

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> halves = Footprints([shapely.box(-60, -30, -2, 30), shapely.box(2, -30, 60, 30)],
    ...                     ["west", "east"], {}, "EPSG:32633")
    >>> zone = build_site(SiteInputs(footprints=fp, flight_area=halves)).zone
    >>> home_part(zone, [[30.0, 0.0], [40.0, 0.0], [-30.0, 0.0]]).bounds
    (2.0, -30.0, 60.0, 30.0)
    """
    fly = flyable_area(zone)
    if fly is None or fly.n_parts < 2:
        return None if fly is None else fly.polygon
    part = fly.part_of(points)
    part = part[part >= 0]
    k = int(np.bincount(part, minlength=fly.n_parts).argmax()) if len(part) else 0
    return shapely.get_parts(fly.polygon)[k]


def safe_height_over(zone: SafeZone, a, b) -> float:
    """Lowest height (local z) above every obstacle and above min AGL along the plan line a -> b.

    Parameters
    ----------
    zone : SafeZone
    a, b : (2,) float
        plan ends of the line (local; more coordinates are ignored)

    Returns
    -------
    float
        the height (local z)

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> zone = build_site(SiteInputs(footprints=fp)).zone
    >>> safe_height_over(zone, [-30.0, 0.0], [30.0, 0.0])  # the 12 m building + 5 m margin
    17.0
    >>> safe_height_over(zone, [-30.0, 20.0], [30.0, 20.0])  # flat ground + 10 m min AGL
    10.0
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    length = float(np.hypot(*(b[:2] - a[:2])))
    # as fine as the zone's own segment test, so no ceiling cell between samples is missed
    step = min(2.0, zone.ceiling.cell / 2.0) if zone.ceiling is not None else 2.0
    n = max(int(math.ceil(length / step)), 1) + 1
    t = np.linspace(0.0, 1.0, n)[:, None]
    xy = a[:2] + t * (b[:2] - a[:2])
    z = float(np.max(zone.ground.height_at(xy[:, 0], xy[:, 1]) + zone.min_agl))
    if zone.ceiling is not None:
        row, col, ok = zone.ceiling.index(xy[:, 0], xy[:, 1])
        c = np.where(ok, zone.ceiling.z[row, col], -np.inf)
        c = c[np.isfinite(c)]
        if c.size:
            z = max(z, float(c.max()))
    if len(zone.polygons):
        line = shapely.LineString(xy) if length > 0 else shapely.Point(xy[0])
        hits = zone.prisms_meeting(line)
        if len(hits):
            z = max(z, float(zone.z_top[hits].max()))
    return z


def escape(zone: SafeZone, p, area: FlightArea | None = None, toward=None, reach: float | None = None) -> np.ndarray | None:
    """The way out from ``p (3,)`` to open sky (:meth:`SafeZone.open_above`).

    Only a part that does not reach the ground (a bridge, an overhang) hangs over anything: a
    view under it is flown to sideways, at its own height, from the nearest open sky.

    Parameters
    ----------
    zone : SafeZone
    p : (3,) float
        the point (local)
    area : FlightArea, optional
        the straight leg out stays inside it
    toward : (2,) float, optional
        where the flight goes on to (plan); the way out that makes that way shortest wins
        (default: the nearest)
    reach : float, optional
        farthest (m) to look (default :data:`ESCAPE_REACH`)

    Returns
    -------
    (0, 3) float, (1, 3) float or None
        ``(0, 3)`` when nothing hangs over ``p``; else ``(1, 3)``: a point at ``p``'s height with
        open sky above it, reached from ``p`` by a clear straight leg; None when there is none
        within ``reach`` m (or ``p`` lies inside the zone)

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> zone = build_site(SiteInputs(footprints=fp)).zone
    >>> escape(zone, [-30.0, 0.0, 15.0]).shape
    (0, 3)
    >>> escape(zone, [0.0, 0.0, 5.0]) is None
    True
    """
    p = np.asarray(p, dtype=float)
    if zone.open_above(p[None])[0]:
        return np.zeros((0, 3))
    if zone.contains(p[None])[0]:
        return None
    reach = ESCAPE_REACH if reach is None else float(reach)
    r = np.arange(_ESCAPE_STEP, reach + _ESCAPE_STEP / 2, _ESCAPE_STEP)
    ang = np.arange(_ESCAPE_DIRECTIONS) * (2.0 * np.pi / _ESCAPE_DIRECTIONS)
    t = None if toward is None else np.asarray(toward, dtype=float)
    # without a destination the nearest way out wins: rings of 10 m, nearest first (most ways
    # out are a few metres long); with one, the whole reach at once
    band = 20 if t is None else len(r)
    for s0 in range(0, len(r), band):
        R, A = (v.ravel() for v in np.meshgrid(r[s0 : s0 + band], ang))
        c = np.column_stack([p[0] + R * np.cos(A), p[1] + R * np.sin(A), np.full(len(R), p[2])])
        c = c[zone.open_above(c)]
        if area is not None and len(c):
            c = c[area.segments_inside(np.broadcast_to(p, c.shape), c)]
        if not len(c):
            continue
        cost = np.hypot(c[:, 0] - p[0], c[:, 1] - p[1])
        if t is not None:
            cost = cost + np.hypot(c[:, 0] - t[0], c[:, 1] - t[1])
        c = c[np.argsort(cost, kind="stable")]
        for s in range(0, len(c), 256):
            batch = c[s : s + 256]
            ok = np.flatnonzero(zone.segments_clear(np.broadcast_to(p, batch.shape), batch))
            if len(ok):
                return batch[ok[0]][None]
    return None


def _escape(zone: SafeZone, p, area: FlightArea | None, toward=None) -> np.ndarray | None:
    """:func:`escape` inside ``area``, else (none there) anywhere in the flyable area: the best
    there is, and the check of the finished paths against the zones' areas reports it."""
    out = escape(zone, p, area, toward)
    if out is None and area is not None:
        out = escape(zone, p, None, toward)
    return out


def reachable(zone: SafeZone, points, area: FlightArea | None = None) -> np.ndarray:
    """``(n,) bool``: which ``points (n, 3)`` a flight can reach: outside the zone, with open
    sky above them or a way out to it (:func:`escape`).

    Parameters
    ----------
    zone : SafeZone
    points : (n, 3) float
        local points
    area : FlightArea, optional
        the ways out stay inside it where they can

    Returns
    -------
    (n,) bool

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> zone = build_site(SiteInputs(footprints=fp)).zone
    >>> reachable(zone, [[-30.0, 0.0, 15.0], [0.0, 0.0, 5.0], [0.0, 0.0, 30.0]]).tolist()
    [True, False, True]
    """
    p = np.atleast_2d(np.asarray(points, dtype=float))
    ok = zone.open_above(p)
    under = np.flatnonzero(~ok)
    if len(under):
        under = under[~zone.contains(p[under])]
    for k in under:
        ok[k] = _escape(zone, p[k], area) is not None
    return ok


def _over(zone: SafeZone, a: np.ndarray, b: np.ndarray, corners: np.ndarray, clearance: float) -> np.ndarray:
    """Up at ``a``, through the plan ``corners (k, 2)``, down at ``b``: the waypoints strictly
    between them, at one height above every obstacle along the way (plus ``clearance``)."""
    xy = np.vstack([a[None, :2], corners, b[None, :2]])
    over = max(safe_height_over(zone, xy[k], xy[k + 1]) for k in range(len(xy) - 1))
    z = max(a[2], b[2], over + clearance)
    return np.column_stack([xy, np.full(len(xy), z)])


def connect(zone: SafeZone, a, b, clearance: float = 2.0, area: FlightArea | None = None) -> tuple[np.ndarray, list[str]]:
    """Waypoints strictly between ``a`` and ``b`` that make the route clear (empty if the
    straight leg is), and their kinds.

    A blocked leg becomes an up-and-over detour: climb at ``a`` above every obstacle along the
    leg, cross, descend at ``b``.  An end under an overhang (a bridge) is first left sideways at
    its own height to the nearest open sky (:func:`escape`, inside ``area`` where it can be).

    Parameters
    ----------
    zone : SafeZone
    a, b : (3,) float
        the leg's ends (local)
    clearance : float
        how far (m) a detour stays above the obstacles along the leg
    area : FlightArea, optional
        the plan area the route should stay in

    Returns
    -------
    waypoints : (k, 3) float
        the waypoints between ``a`` and ``b`` (``(0, 3)`` when the straight leg is clear)
    kinds : list of str
        the kind of each waypoint (``"detour"``)

    Raises
    ------
    RouteError
        when an end has no way out within :data:`ESCAPE_REACH`, or the ends lie on two sides
        of a gap in the data

    Examples
    --------
    One 12 m building, a 5 m margin: a leg across it climbs over at 12 + 5 + 2 m.

    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> zone = build_site(SiteInputs(footprints=fp)).zone
    >>> waypoints, kinds = connect(zone, [-30.0, 0.0, 15.0], [30.0, 0.0, 15.0])
    >>> waypoints.tolist(), kinds
    ([[-30.0, 0.0, 19.0], [30.0, 0.0, 19.0]], ['detour', 'detour'])
    >>> connect(zone, [-30.0, 20.0, 15.0], [30.0, 20.0, 15.0])[0].shape
    (0, 3)
    """
    a = np.asarray(a, dtype=float)
    b = np.asarray(b, dtype=float)
    if zone.segments_clear(a[None], b[None])[0]:
        return np.zeros((0, 3)), []
    pts = _over(zone, a, b, np.zeros((0, 2)), clearance)
    path = np.vstack([a[None], pts, b[None]])
    if zone.segments_clear(path[:-1], path[1:]).all():
        return pts, [DETOUR] * len(pts)
    out_a = _escape(zone, a, area, toward=b)
    out_b = _escape(zone, b, area, toward=a)
    if out_a is None or out_b is None:
        end = a if out_a is None else b
        why = ("lies inside the safe-flying zone" if zone.contains(end[None])[0]
               else f"has an obstacle over it and no open sky within {ESCAPE_REACH:g} m at its height")
        raise RouteError(
            f"no clear route from ({a[0]:.1f}, {a[1]:.1f}, {a[2]:.1f}) to ({b[0]:.1f}, {b[1]:.1f}, {b[2]:.1f}) "
            f"(local m): ({end[0]:.1f}, {end[1]:.1f}, {end[2]:.1f}) {why}; drop that view or give another take-off point"
        )
    ea = out_a[-1] if len(out_a) else a
    eb = out_b[-1] if len(out_b) else b
    if zone.segments_clear(ea[None], eb[None])[0] and (area is None or area.segments_inside(ea, eb)[0]):
        mid = np.zeros((0, 3))
    else:
        corners = plan_route(zone, area, ea, eb)
        if corners is None:
            raise across_gap_error(f"from ({a[0]:.1f}, {a[1]:.1f}, {a[2]:.1f}) to ({b[0]:.1f}, {b[1]:.1f}, {b[2]:.1f})")
        mid = _over(zone, ea, eb, corners, clearance)
    pts = np.vstack([out_a, mid, out_b[::-1]])
    path = np.vstack([a[None], pts, b[None]])
    if not zone.segments_clear(path[:-1], path[1:]).all():
        raise RouteError(
            f"no clear route from ({a[0]:.1f}, {a[1]:.1f}, {a[2]:.1f}) to ({b[0]:.1f}, {b[1]:.1f}, {b[2]:.1f}) "
            "(local m) even through open sky; drop that view or give another take-off point"
        )
    return pts, [DETOUR] * len(pts)


def across_gap_error(where: str) -> RouteError:
    """No route ``where`` (two points, local m) inside the area the data covers."""
    return RouteError(
        f"no route {where} (local m) inside the area the data covers: they lie on two sides of a gap in the "
        "data (water, a channel); give a take-off point on the views' side or a {flight_area}", param="flight_area")


def plan_route(zone: SafeZone, area: FlightArea | None, a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Plan corners ``(k, 2)`` between ``a`` and ``b``: the shortest route inside ``area``, else
    (the ends lie in two parts of it: a channel, a hole cuts the zone's area) inside the whole
    flyable area, whose paths the check against the zones' areas then reports.  None where no
    route exists even there: the ends are in two parts of the flyable area, which the view
    planner and :func:`build_flights` keep out of one flight (:meth:`FlightArea.part_of`)."""
    fly = flyable_area(zone)
    for where in (area, fly) if area is not fly else (area,):
        if where is None:
            continue
        r = where.route(a, b)
        if r is not None:
            return r
    if area is None and fly is None:
        return np.zeros((0, 2))
    return None


#: most rounds of :func:`route_around`: each adds the obstacles the route met at its height as
#: holes of the area and routes again; a route still blocked after them climbs over instead
AROUND_ROUNDS = 6

#: the box (m beyond the obstacles' hull) a route round them is planned in; with an end outside
#: it (a take-off point farther away) there is no way round, and the leg climbs over
AROUND_REACH = 2000.0


def route_around(zone: SafeZone, area: FlightArea | None, a, b, z: float, clearance: float = 2.0) -> np.ndarray | None:
    """Waypoints ``(k, 3)`` at height ``z``, strictly between the plan points ``a`` and ``b``,
    of the shortest route around the obstacles that reach above ``z - clearance``; None where
    there is none.

    The safe zone's prisms (their dilated plan polygons) that the route meets at ``z`` are
    gone round: the shortest route round their convex hull, planned again with the prisms that
    route meets, up to :data:`AROUND_ROUNDS` times.  The route found must stay inside the area
    (``area``, else the flyable area) and above everything else along it (the ground, a DSM's
    cells: :func:`safe_height_over`) by ``clearance``.  A tall
    building between the take-off point and a view low on its far side is flown round at the
    view's height instead of climbed over.

    Parameters
    ----------
    zone : SafeZone
    area : FlightArea, optional
        the plan area the route stays in
    a, b : (2+,) float
        the ends (local; only the plan position counts)
    z : float
        the route's height (local)
    clearance : float
        how far (m) the route stays above the obstacles it passes over

    Returns
    -------
    (k, 3) float or None
        the corners at ``z`` (``(0, 3)``: the straight plan line is clear at ``z``)

    Examples
    --------
    A 40 m building (its safe zone 5 m wider and higher) between two points at 15 m: round its
    side at 15 m, half a metre off the zone's rounded corners (the area's outline simplified
    inward).

    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [40.0]}, "EPSG:32633")
    >>> zone = build_site(SiteInputs(footprints=fp)).zone
    >>> route_around(zone, None, [-5.0, -30.0], [-5.0, 30.0], 15.0).round(1).tolist()
    [[-15.5, -5.0, 15.0], [-15.5, 5.0, 15.0]]
    >>> route_around(zone, None, [-5.0, -30.0], [-5.0, 30.0], 60.0).shape  # above it: straight
    (0, 3)
    """
    a = np.asarray(a, dtype=float)[:2]
    b = np.asarray(b, dtype=float)[:2]
    where = area if area is not None else flyable_area(zone)
    holes: frozenset = frozenset()
    for _ in range(AROUND_ROUNDS):
        if holes:
            key = ("around", holes)
            fa = zone.derived.get(key)
            if fa is None:
                # round the convex hull of the obstacles met: one hole, whose corners are the
                # whole graph (the area's own outline is checked afterwards), so the graph is
                # small and shared by every route round the same obstacles
                hull = shapely.union_all(zone.polygons[sorted(holes)]).convex_hull
                x0, y0, x1, y1 = hull.bounds
                box = shapely.box(x0 - AROUND_REACH, y0 - AROUND_REACH, x1 + AROUND_REACH, y1 + AROUND_REACH)
                fa = zone.derived[key] = FlightArea(box.difference(hull))
            corners = fa.route(a, b)
        else:
            corners = where.route(a, b) if where is not None else np.zeros((0, 2))
        if corners is None:
            return None
        xy = np.vstack([a[None], corners, b[None]])
        if where is not None and not where.segments_inside(xy[:-1], xy[1:]).all():
            return None
        line = shapely.LineString(xy) if len(xy) > 1 and np.ptp(xy, axis=0).any() else shapely.Point(a)
        hit = zone.prisms_meeting(line)
        block = hit[(zone.z_top[hit] + clearance > z) & (zone.z_bottom[hit] < z + clearance)]
        new = frozenset(int(k) for k in block) - holes
        if not new:
            break
        holes = holes | new
    else:
        return None
    over = max(safe_height_over(zone, xy[k], xy[k + 1]) for k in range(len(xy) - 1))
    if over + clearance > z:
        return None
    return np.column_stack([corners, np.full(len(corners), float(z))])


def _lift(zone: SafeZone, xy: np.ndarray, z: np.ndarray, clearance: float) -> np.ndarray:
    """Route corners ``(k, 3)`` at heights ``z``, raised above the safe-flying zone where inside it."""
    pts = np.column_stack([xy, z])
    if not len(pts):
        return pts
    for k in np.flatnonzero(zone.contains(pts)):
        pts[k, 2] = max(pts[k, 2], safe_height_over(zone, pts[k], pts[k]) + clearance)
    return pts


def chain(zone: SafeZone, pts: np.ndarray, clearance: float, area: FlightArea | None = None) -> np.ndarray:
    """Waypoints strictly between ``pts[0]`` and ``pts[-1]``: the corners ``pts[1:-1]`` with the
    detours that make each straight piece clear."""
    out = []
    for k in range(len(pts) - 1):
        if k:
            out.append(pts[k][None])
        out.append(connect(zone, pts[k], pts[k + 1], clearance, area)[0])
    return np.vstack(out) if out else np.zeros((0, 3))


def leg(zone: SafeZone, a: np.ndarray, b: np.ndarray, clearance: float, area: FlightArea | None) -> np.ndarray:
    """Waypoints strictly between two views: through the area's interior, then clear of the zone;
    where that climbs over an obstacle, round it at the higher view's height instead when that is
    the shorter way (:func:`_around_leg`)."""
    corners = plan_route(zone, area, a, b)
    if corners is None or not len(corners):
        pts = connect(zone, a, b, clearance, area)[0]
    else:
        xy = np.vstack([a[None, :2], corners, b[None, :2]])
        s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
        z = a[2] + (b[2] - a[2]) * s[1:-1] / max(s[-1], 1e-12)  # as the straight leg would climb
        pts = chain(zone, np.vstack([a[None], _lift(zone, corners, z, clearance), b[None]]), clearance, area)
    if not len(pts) or float(pts[:, 2].max()) <= max(a[2], b[2]) + clearance:
        return pts  # straight, or no higher than the views: nothing to go round
    other = _around_leg(zone, a, b, clearance, area)
    if other is None:
        return pts

    def length(p):
        path = np.vstack([a[None], p, b[None]])
        return float(np.linalg.norm(np.diff(path, axis=0), axis=1).sum())

    return other if length(other) < length(pts) else pts


def _around_leg(zone: SafeZone, a: np.ndarray, b: np.ndarray, clearance: float, area: FlightArea | None):
    """The waypoints of a leg between two views round the obstacles above the higher of them, at
    its height (:func:`route_around`; up or down at the lower view first), or None where that
    route is not clear."""
    z = float(max(a[2], b[2]))
    corners = route_around(zone, area, a, b, z, clearance)
    if corners is None or not len(corners):
        return None
    ends = [np.array([a[0], a[1], z])] if a[2] < z - 1e-9 else []
    tail = [np.array([b[0], b[1], z])] if b[2] < z - 1e-9 else []
    pts = np.vstack([*ends, corners, *tail])
    path = np.vstack([a[None], pts, b[None]])
    if not zone.segments_clear(path[:-1], path[1:]).all():
        return None
    if area is not None and not area.segments_inside(path[:-1], path[1:]).all():
        return None
    return pts


def column_clear(zone: SafeZone, xy: np.ndarray, height: float) -> np.ndarray:
    """``(n,) bool``: the vertical column from the ground to ``height`` above it is clear of buildings.

    Parameters
    ----------
    zone : SafeZone
    xy : (n, 2) float
        plan positions (local)
    height : float
        height of the column above the ground (m)

    Returns
    -------
    (n,) bool

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> zone = build_site(SiteInputs(footprints=fp)).zone
    >>> column_clear(zone, np.array([[0.0, 0.0], [30.0, 0.0]]), 20.0).tolist()
    [False, True]
    """
    g = zone.ground.height_at(xy[:, 0], xy[:, 1])
    a = np.column_stack([xy, g])
    b = np.column_stack([xy, g + height])
    return buildings_only(zone).segments_clear(a, b)
