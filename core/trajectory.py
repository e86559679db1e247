"""Collision-free flights from ordered views (paper section 3.4, Table 7).

A flight is: take-off from the ground, a vertical climb to a transit height, the transit to the
first view, the views in tour order, the return to above the take-off point and the landing —
every leg explicit, none left to an autopilot's return-to-home.  Every straight leg is checked
against the safe-flying zone; a blocked one is replaced by an up-and-over detour (climb to
above the highest obstacle along the leg, cross, descend) that is checked again.  The vertical
take-off and landing legs are the only legs allowed below the minimum height above ground, and
only straight above the take-off point, clear of every building.

A sub-zone's tour is cut into flights that fit one battery: leg times at cruise speed (climb and
descent at their own speeds), a hover per view for the shot, transit out and back included.

With a :class:`FlightArea` (a zone's plan polygon the flight must stay in), a leg whose plan
projection leaves the area is replaced by the shortest route through the area's interior (a
visibility graph over its reflex corners); each piece is then checked against the safe-flying
zone as above.  Up-and-over detours are vertical, so they keep the plan projection.
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass, field

import numpy as np
import shapely
from scipy.sparse.csgraph import dijkstra

from .drones import Drone
from .errors import InputError
from .grid import simplify_inward
from .safezone import SafeZone

__all__ = [
    "FlightOptions",
    "Flight",
    "FlightArea",
    "RouteError",
    "connect",
    "escape",
    "reachable",
    "safe_height_over",
    "build_flights",
    "flight_statistics",
    "interpolated_images",
    "choose_takeoff",
    "validate_takeoff",
    "flyable_area",
    "respace",
    "same_part",
    "home_part",
    "reach_mask",
    "takeoff_parts",
]

TAKEOFF, CLIMB, TRANSIT, DETOUR, VIEW, RETURN, LAND = "takeoff", "climb", "transit", "detour", "view", "return", "land"


#: farthest (m) a flight goes sideways, at a view's height, from under an overhang (a bridge) to
#: open sky; a view with no open sky within it is not a view a flight can reach
ESCAPE_REACH = 60.0
_ESCAPE_STEP = 0.5
_ESCAPE_DIRECTIONS = 48


class RouteError(InputError):
    """No clear route between two points of a flight."""


@dataclass(frozen=True)
class FlightOptions:
    #: horizontal speed (m/s); None = the drone's cruise speed
    speed: float | None = None
    #: seconds between interpolated photos on survey legs (paper: 3 s at 5 m/s)
    photo_interval_s: float = 3.0
    #: hover at each view for the gimbal to settle and the shot (s)
    shot_time_s: float = 2.0
    #: clearance added above the highest obstacle of a detour or transit (m)
    clearance: float = 2.0
    #: most views in one flight (mission waypoint or item limits); None = the battery decides
    max_views: int | None = None
    #: most waypoints in one flight, take-off to landing, detours included (e.g. a DJI app's
    #: limit); None = no limit
    max_waypoints: int | None = None
    #: most autopilot mission items in one flight (PX4 500, ArduPilot 700), counted as
    #: ``items_per_view`` per view, one per other waypoint, one more per ``split_leg_m`` of a
    #: leg (the autopilot's longest leg) and ``items_fixed`` for take-off, return and landing
    #: consecutive waypoints closer than this (m) are merged or moved apart; 1.0 m by default in
    #: every format (DJI's SDK needs 0.5-2,000 m between adjacent waypoints: down to 0.5 is
    #: allowed); views closer than that are one station (see the writers)
    min_spacing: float = 1.0
    max_items: int | None = None
    items_per_view: int = 1
    split_leg_m: float | None = None
    items_fixed: int = 4


@dataclass
class Flight:
    """One battery's flight.

    Attributes
    ----------
    path : (m, 3) float
        every waypoint, local coordinates, take-off (ground) first and landing (ground) last
    kind : (m,) object
        what each waypoint is: takeoff, climb, transit, detour, view, return, land
    view : (m,) int
        index of the view at a ``view`` waypoint (into the views the flight was built from), else -1
    """

    zone: int
    subzone: int
    id: int
    path: np.ndarray
    kind: np.ndarray
    view: np.ndarray
    time_s: float
    stats: dict = field(default_factory=dict)

    @property
    def length_m(self) -> float:
        return float(np.linalg.norm(np.diff(self.path, axis=0), axis=1).sum())

    @property
    def view_ids(self) -> np.ndarray:
        return self.view[self.view >= 0]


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


def _buildings_only(zone: SafeZone) -> SafeZone:
    """The zone without its minimum-height layer: what the take-off and landing legs must avoid.

    Built once per zone (it rebuilds the zone's trees) and kept on the zone.
    """
    cached = getattr(zone, "_buildings_only", None)
    if cached is None:
        cached = dataclasses.replace(zone, min_agl=0.0)
        zone._buildings_only = cached
    return cached


def flyable_area(zone: SafeZone) -> FlightArea | None:
    """The zone's flyable area as a :class:`FlightArea` (built once, kept on the zone), or None."""
    if getattr(zone, "flyable", None) is None:
        return None
    cached = getattr(zone, "_flyable_area", None)
    if cached is None:
        cached = FlightArea(zone.flyable)
        zone._flyable_area = cached
    return cached


def same_part(zone: SafeZone, origin, points) -> np.ndarray:
    """``(n,) bool``: which plan ``points (n, 2+)`` lie in the part of the flyable area that holds
    ``origin`` (a take-off point): those a route inside the area the data covers joins to it.
    All of them without a flyable area, or where ``origin`` or a point lies outside it (the
    zone's own checks report those)."""
    p = np.atleast_2d(np.asarray(points, dtype=float))
    fly = flyable_area(zone)
    if fly is None or fly.n_parts < 2 or not len(p):
        return np.ones(len(p), dtype=bool)
    home = fly.part_of(np.asarray(origin, dtype=float)[None])[0]
    part = fly.part_of(p)
    return (home < 0) | (part < 0) | (part == home)


#: a part of the flyable area (cut off by water, a channel) gets a take-off point of its own when
#: it holds at least this share of its zone's views; the views of smaller parts (islands, a
#: quay between two channels) are unreachable
MIN_PART_SHARE = 0.1


def takeoff_parts(zone: SafeZone, xy: np.ndarray) -> list[np.ndarray]:
    """The views (plan ``xy (n, 2)``) of one zone grouped by the take-off point they fly from:
    ``(n,) bool`` masks, largest first.  One group without a flyable area or where it is in one
    piece; else one per part of it that holds at least :data:`MIN_PART_SHARE` of the views (the
    largest part also takes the views outside the flyable area); views in smaller parts are in
    no group."""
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
    or the whole flyable area (None without one): where a flight over them takes off."""
    fly = flyable_area(zone)
    if fly is None or fly.n_parts < 2:
        return None if fly is None else fly.polygon
    part = fly.part_of(points)
    part = part[part >= 0]
    k = int(np.bincount(part, minlength=fly.n_parts).argmax()) if len(part) else 0
    return shapely.get_parts(fly.polygon)[k]


def safe_height_over(zone: SafeZone, a, b) -> float:
    """Lowest height (local z) above every obstacle and above min AGL along the plan line a -> b."""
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
        hits = zone._tree.query(line, predicate="intersects")
        if len(hits):
            z = max(z, float(zone.z_top[hits].max()))
    return z


def escape(zone: SafeZone, p, area: FlightArea | None = None, toward=None, reach: float | None = None) -> np.ndarray | None:
    """The way out from ``p (3,)`` to open sky (:meth:`SafeZone.open_above`).

    ``(0, 3)`` when nothing hangs over ``p``; else ``(1, 3)``: a point at ``p``'s height with
    open sky above it, reached from ``p`` by a clear straight leg (inside ``area``), the one that
    makes the way on to ``toward`` (plan; default: nowhere) shortest; None when there is none
    within ``reach`` (default :data:`ESCAPE_REACH`) m.

    Only a part that does not reach the ground (a bridge, an overhang) hangs over anything: a
    view under it is flown to sideways, at its own height, from the nearest open sky.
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
    sky above them or a way out to it (:func:`escape`)."""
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
    Raises :class:`RouteError` when an end has no way out within :data:`ESCAPE_REACH`.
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
        corners = _plan_route(zone, area, ea, eb)
        if corners is None:
            raise _across_gap(f"from ({a[0]:.1f}, {a[1]:.1f}, {a[2]:.1f}) to ({b[0]:.1f}, {b[1]:.1f}, {b[2]:.1f})")
        mid = _over(zone, ea, eb, corners, clearance)
    pts = np.vstack([out_a, mid, out_b[::-1]])
    path = np.vstack([a[None], pts, b[None]])
    if not zone.segments_clear(path[:-1], path[1:]).all():
        raise RouteError(
            f"no clear route from ({a[0]:.1f}, {a[1]:.1f}, {a[2]:.1f}) to ({b[0]:.1f}, {b[1]:.1f}, {b[2]:.1f}) "
            "(local m) even through open sky; drop that view or give another take-off point"
        )
    return pts, [DETOUR] * len(pts)


def _across_gap(where: str) -> RouteError:
    """No route ``where`` (two points, local m) inside the area the data covers."""
    return RouteError(
        f"no route {where} (local m) inside the area the data covers: they lie on two sides of a gap in the "
        "data (water, a channel); give a take-off point on the views' side or a {flight_area}", param="flight_area")


def _leg_times(path: np.ndarray, speed: float, drone: Drone) -> np.ndarray:
    d = np.diff(path, axis=0)
    horiz = np.hypot(d[:, 0], d[:, 1]) / speed
    up = np.clip(d[:, 2], 0.0, None) / drone.climb_speed
    down = np.clip(-d[:, 2], 0.0, None) / drone.descent_speed
    return horiz + up + down


def interpolated_images(length_m, speed: float, interval_s: float):
    """Photos taken every ``interval_s`` seconds at ``speed`` over legs of ``length_m`` (floor per leg)."""
    step = speed * interval_s
    return np.floor(np.asarray(length_m, dtype=float) / step + 1e-9).astype(np.int64)


def _plan_route(zone: SafeZone, area: FlightArea | None, a: np.ndarray, b: np.ndarray) -> np.ndarray:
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


def _lift(zone: SafeZone, xy: np.ndarray, z: np.ndarray, clearance: float) -> np.ndarray:
    """Route corners ``(k, 3)`` at heights ``z``, raised above the safe-flying zone where inside it."""
    pts = np.column_stack([xy, z])
    if not len(pts):
        return pts
    for k in np.flatnonzero(zone.contains(pts)):
        pts[k, 2] = max(pts[k, 2], safe_height_over(zone, pts[k], pts[k]) + clearance)
    return pts


def _chain(zone: SafeZone, pts: np.ndarray, clearance: float, area: FlightArea | None = None) -> np.ndarray:
    """Waypoints strictly between ``pts[0]`` and ``pts[-1]``: the corners ``pts[1:-1]`` with the
    detours that make each straight piece clear."""
    out = []
    for k in range(len(pts) - 1):
        if k:
            out.append(pts[k][None])
        out.append(connect(zone, pts[k], pts[k + 1], clearance, area)[0])
    return np.vstack(out) if out else np.zeros((0, 3))


def _leg(zone: SafeZone, a: np.ndarray, b: np.ndarray, clearance: float, area: FlightArea | None) -> np.ndarray:
    """Waypoints strictly between two views: through the area's interior, then clear of the zone."""
    corners = _plan_route(zone, area, a, b)
    if corners is None or not len(corners):
        return connect(zone, a, b, clearance, area)[0]
    xy = np.vstack([a[None, :2], corners, b[None, :2]])
    s = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(xy, axis=0).T))])
    z = a[2] + (b[2] - a[2]) * s[1:-1] / max(s[-1], 1e-12)  # as the straight leg would climb
    return _chain(zone, np.vstack([a[None], _lift(zone, corners, z, clearance), b[None]]), clearance, area)


def _out_and_back(zone: SafeZone, takeoff: np.ndarray, view: np.ndarray, opts: FlightOptions, back: bool,
                  area: FlightArea | None = None):
    """Waypoints and kinds from the take-off point to a view (or back), ground to ground."""
    a, b = (view, takeoff) if back else (takeoff, view)
    corners = _plan_route(zone, area, a, b)
    if corners is None:
        raise _across_gap(f"between the take-off point and the view at ({view[0]:.1f}, {view[1]:.1f}, {view[2]:.1f})")
    xy = np.vstack([a[None, :2], corners, b[None, :2]])
    over = max(safe_height_over(zone, xy[k], xy[k + 1]) for k in range(len(xy) - 1))
    z = max(over + opts.clearance, takeoff[2] + zone.min_agl)
    above = np.array([takeoff[0], takeoff[1], z])
    ground_zone = _buildings_only(zone)
    # The vertical leg at the take-off point is checked against the buildings only (it starts
    # or ends below min AGL by nature); the rest against the whole zone.
    if not ground_zone.segments_clear(takeoff[None], above[None])[0]:
        raise RouteError(
            "the take-off point is inside or under the safe-flying zone of a building or another obstacle "
            "(a tree, a mast); move it to open ground"
        )
    # transit corners at the transit height, which clears everything along the route
    lifted = np.column_stack([corners, np.full(len(corners), z)])
    if back:
        # corners run from a (the view) to b (the take-off point)
        mid = _chain(zone, np.vstack([view[None], lifted, above[None]]), opts.clearance, area)
        pts = np.vstack([mid, above[None], takeoff[None]])
        return pts, [RETURN] * len(mid) + [RETURN, LAND]
    mid = _chain(zone, np.vstack([above[None], lifted, view[None]]), opts.clearance, area)
    pts = np.vstack([takeoff[None], above[None], mid])
    return pts, [TAKEOFF, CLIMB] + [TRANSIT] * len(mid)


def build_flights(
    view_pos: np.ndarray, order: np.ndarray, takeoff: np.ndarray, zone: SafeZone, drone: Drone,
    options: FlightOptions | None = None, zone_id: int = 1, subzone_id: int = 1, first_flight_id: int = 1,
    area: FlightArea | None = None, skipped: list | None = None,
) -> list[Flight]:
    """Cut the tour ``order`` over ``view_pos (n, 3)`` into battery-sized, collision-free flights.

    Greedy along the tour: a flight takes the next view while take-off, transit, the survey so
    far, the shots and the return still fit the battery after the reserve.

    Parameters
    ----------
    view_pos : (n, 3) float
        view positions (local), outside the safe-flying zone
    order : (k,) int
        the tour: indices into ``view_pos``
    takeoff : (3,) float
        take-off point on the ground (local)
    area : FlightArea, optional
        plan polygon the flights stay in (the zone's flight area; default the safe zone's
        flyable area): legs leaving it are routed through its interior.  The take-off point
        and the views should lie inside it.
    skipped : list, optional
        gets the views of ``order`` no flight can reach (under an overhang with no open sky
        within :data:`ESCAPE_REACH` at their height, :func:`reachable`): they are left out
        of the flights, never a reason to refuse the tour.  The view planner keeps no such view.
    """
    opts = options or FlightOptions()
    if area is None:
        area = flyable_area(zone)
    speed = float(opts.speed if opts.speed is not None else drone.cruise_speed)
    if not (drone.min_speed <= speed <= drone.max_speed):
        raise InputError(
            f"speed {speed} m/s is outside {drone.name}'s range {drone.min_speed}-{drone.max_speed} m/s; give another {{speed}}"
        , param="speed")
    budget = drone.usable_s
    takeoff = np.asarray(takeoff, dtype=float)
    order = np.asarray(order, dtype=np.int64)
    # a view outside the zone that no flight can reach is left out (a view inside it is an error,
    # reported by the route to it)
    view_pos = np.asarray(view_pos, dtype=float)
    lost = ~reachable(zone, view_pos[order], area) & ~zone.contains(view_pos[order])
    # ... and so is a view across a gap in the data from the take-off point (another part of the
    # flyable area: no route joins them inside the area the data covers)
    lost |= ~same_part(zone, takeoff, view_pos[order])
    if lost.any():
        if skipped is not None:
            skipped.extend(int(v) for v in order[lost])
        order = order[~lost]
    pts = view_pos[order]
    # Survey legs between consecutive tour views, with their detours, once.
    legs = []
    ok = zone.segments_clear(pts[:-1], pts[1:]) if len(pts) > 1 else np.zeros(0, bool)
    if area is not None and len(pts) > 1:
        ok &= area.segments_inside(pts[:-1], pts[1:])
    for k in range(len(pts) - 1):
        extra = np.zeros((0, 3)) if ok[k] else _leg(zone, pts[k], pts[k + 1], opts.clearance, area)
        piece = np.vstack([pts[k][None], extra, pts[k + 1][None]])
        legs.append((extra, float(_leg_times(piece, speed, drone).sum()), len(extra) + _splits(piece, opts)))
    flights: list[Flight] = []
    i = 0
    while i < len(order):
        out_p, out_k = _out_and_back(zone, takeoff, pts[i], opts, back=False, area=area)
        t_out = float(_leg_times(np.vstack([out_p, pts[i][None]]), speed, drone).sum())
        survey = opts.shot_time_s
        n_wp = len(out_p) + 1
        # mission items so far: take-off, return and landing, the way out, the first view
        n_it = opts.items_fixed + len(out_p) + _splits(np.vstack([out_p, pts[i][None]]), opts) + opts.items_per_view
        best = None
        over_wp = False
        j = i
        while j < len(order) and (opts.max_views is None or j - i < opts.max_views):
            back_p, back_k = _out_and_back(zone, takeoff, pts[j], opts, back=True, area=area)
            t_back = float(_leg_times(np.vstack([pts[j][None], back_p]), speed, drone).sum())
            t = t_out + survey + t_back
            if t > budget:
                break
            if opts.max_waypoints is not None and n_wp + len(back_p) > opts.max_waypoints:
                over_wp = True
                break
            back_items = len(back_p) + _splits(np.vstack([pts[j][None], back_p]), opts)
            if opts.max_items is not None and n_it + back_items > opts.max_items:
                over_wp = True
                break
            best = (j, back_p, back_k, t)
            if j + 1 < len(order):
                survey += legs[j][1] + opts.shot_time_s
                n_wp += len(legs[j][0]) + 1
                n_it += legs[j][2] + opts.items_per_view
            j += 1
        if best is None and over_wp:
            raise InputError(
                f"a flight to view {int(order[i])} and back needs more than the {opts.max_waypoints} waypoints "
                f"(or {opts.max_items} autopilot items) one mission may hold; give a take-off point closer to the "
                "views ({takeoff})"
            , param="takeoff")
        if best is None:
            raise InputError(
                f"endurance too short: {drone.name} has {budget / 60:.1f} min after the reserve, but the flight "
                f"to view {int(order[i])} and back takes longer; raise {{endurance_min}} or move the take-off point closer"
            , param="endurance_min")
        j, back_p, back_k, t = best
        path, kind, view = [out_p], list(out_k), [-1] * len(out_p)
        for k in range(i, j + 1):
            path.append(pts[k][None])
            kind.append(VIEW)
            view.append(int(order[k]))
            if k < j and len(legs[k][0]):
                path.append(legs[k][0])
                kind += [DETOUR] * len(legs[k][0])
                view += [-1] * len(legs[k][0])
        path.append(back_p)
        kind += back_k
        view += [-1] * len(back_p)
        fpath, fkind, fview = respace(zone, np.vstack(path), np.array(kind, dtype=object),
                                      np.array(view, dtype=np.int64), opts.min_spacing, area)
        f = Flight(zone_id, subzone_id, first_flight_id + len(flights), fpath, fkind, fview, t)
        f.stats = flight_statistics(f, speed, opts.photo_interval_s)
        flights.append(f)
        i = j + 1
    return flights


def respace(zone: SafeZone, path: np.ndarray, kind: np.ndarray, view: np.ndarray, gap: float = 0.6,
            area: FlightArea | None = None):
    """``path (m, 3)``, ``kind``, ``view`` with no two consecutive waypoints closer than ``gap``
    (m), but for pairs of views (one station for the mission writers).

    A close pair's non-view waypoint (a detour, transit or return point; never the take-off,
    the landing or a view) is dropped when the leg that replaces it is clear, else lifted
    until it is ``gap`` away when both its legs stay clear (and inside ``area``), else slid
    along its other leg until it is; identical points always go.  Next to a view, "away" means
    from every view of the station (the run of views closer than ``gap`` to each other), since
    a writer flies a station from its first view's position.
    """
    path, kind, view = path.copy(), kind.copy(), view.copy()

    def clear(a, b):
        ok = zone.segments_clear(a, b)
        return ok & area.segments_inside(a, b) if area is not None else ok

    def station(j):
        """Indices of the views of the station holding view ``j``."""
        lo = hi = j
        while lo > 0 and kind[lo - 1] == VIEW and np.linalg.norm(path[lo] - path[lo - 1]) < gap:
            lo -= 1
        while hi + 1 < len(path) and kind[hi + 1] == VIEW and np.linalg.norm(path[hi + 1] - path[hi]) < gap:
            hi += 1
        return np.arange(lo, hi + 1)

    def near(j, other):
        """The points ``j`` must keep ``gap`` from: ``other``, or its station's views."""
        return path[station(other)] if kind[other] == VIEW else path[other][None]

    fixed = (TAKEOFF, LAND, VIEW)
    i = 1
    while i < len(path):
        both_views = kind[i] == VIEW and kind[i - 1] == VIEW
        if both_views:
            i += 1
            continue
        j_free = i if kind[i] != VIEW else i - 1
        d = float(np.min(np.linalg.norm(near(j_free, i - 1 if j_free == i else i) - path[j_free], axis=1)))
        if d >= gap:
            i += 1
            continue
        cands = [j for j in (i, i - 1) if kind[j] not in fixed and 0 < j < len(path) - 1]
        done = False
        for j in cands:
            if d < 1e-9 or clear(path[j - 1][None], path[j + 1][None])[0]:
                path, kind, view = (np.delete(a, j, axis=0) for a in (path, kind, view))
                done = True
                break
        if not done:
            for j in cands:
                others = near(j, i - 1 if j == i else i)
                dh = np.hypot(others[:, 0] - path[j, 0], others[:, 1] - path[j, 1])
                q = path[j].copy()
                q[2] = float(np.max(others[:, 2] + np.sqrt(np.maximum(gap * gap - dh * dh, 0.0)))) + 1e-3
                if clear(np.array([path[j - 1], q]), np.array([q, path[j + 1]])).all():
                    path[j] = q
                    done = True
                    break
        if not done:
            for j in cands:
                # slide along the leg away from the close neighbour: that leg's rest stays clear
                close = i - 1 if j == i else i
                far = j + 1 if close == j - 1 else j - 1
                others = near(j, close)
                for t in np.linspace(0.1, 0.9, 9):
                    q = path[j] + t * (path[far] - path[j])
                    if np.min(np.linalg.norm(others - q, axis=1)) >= gap and \
                            np.linalg.norm(path[far] - q) >= gap and clear(path[close][None], q[None])[0]:
                        path[j] = q
                        done = True
                        break
                if done:
                    break
        # after a change, look again from the pair before it (a lifted point has two neighbours)
        i = max(i - 1, 1) if done else i + 1
    return path, kind, view


def _splits(piece: np.ndarray, opts: FlightOptions) -> int:
    """Extra autopilot items for the legs of ``piece (k, 3)`` longer than ``opts.split_leg_m``."""
    if opts.split_leg_m is None or len(piece) < 2:
        return 0
    d = np.linalg.norm(np.diff(piece, axis=0), axis=1)
    return int(np.sum(np.ceil(d / opts.split_leg_m - 1e-9).clip(1) - 1))


def flight_statistics(f: Flight, speed: float, photo_interval_s: float) -> dict:
    """Length, time, view and interpolated images of one flight (the paper's Table 7 columns)."""
    seg = np.linalg.norm(np.diff(f.path, axis=0), axis=1)
    # Interpolated photos run on the survey legs only: from a view to the next one
    # (detours between them included), not on take-off, transit and return.
    vi = np.nonzero(f.view >= 0)[0]
    survey = np.zeros(len(seg), dtype=bool)
    if len(vi) > 1:
        survey[vi[0] : vi[-1]] = True
    interp = int(interpolated_images(seg[survey], speed, photo_interval_s).sum())
    n_views = int(len(vi))
    return {
        "length_m": round(float(seg.sum()), 2),
        "time_min": round(f.time_s / 60.0, 2),
        "view_images": n_views,
        "interpolated_images": interp,
        "recorded_images": n_views + interp,
    }


def _column_clear(zone: SafeZone, xy: np.ndarray, height: float) -> np.ndarray:
    """``(n,) bool``: the vertical column from the ground to ``height`` above it is clear of buildings."""
    g = zone.ground.height_at(xy[:, 0], xy[:, 1])
    a = np.column_stack([xy, g])
    b = np.column_stack([xy, g + height])
    return _buildings_only(zone).segments_clear(a, b)


def choose_takeoff(zone: SafeZone, area, view_xy: np.ndarray, spacing: float = 5.0, height: float = 300.0) -> np.ndarray:
    """An open-ground take-off point inside ``area`` (a plan polygon), nearest the views' centre.

    Open ground: the column from the ground to ``height`` above it is clear of the safe-flying
    zone of every building and obstacle (trees, masts), inside the flyable area.  Returns ``(3,)`` local coordinates on the ground.
    """
    minx, miny, maxx, maxy = area.bounds
    xs = np.arange(minx + spacing / 2, maxx, spacing)
    ys = np.arange(miny + spacing / 2, maxy, spacing)
    X, Y = np.meshgrid(xs, ys)
    xy = np.column_stack([X.ravel(), Y.ravel()])
    xy = xy[shapely.contains_xy(area, xy[:, 0], xy[:, 1])]
    if len(xy):
        xy = xy[_column_clear(zone, xy, height)]
    if not len(xy):
        raise InputError("no open ground for a take-off point in the zone; give one with {takeoff}", param="takeoff")
    c = np.asarray(view_xy, dtype=float).mean(axis=0) if len(view_xy) else np.array(area.centroid.coords[0])
    best = xy[np.argmin(np.hypot(xy[:, 0] - c[0], xy[:, 1] - c[1]))]
    return np.array([best[0], best[1], float(zone.ground.height_at([best[0]], [best[1]])[0])])


def validate_takeoff(zone: SafeZone, area, xy, height: float = 300.0, what: str = "take-off point") -> np.ndarray:
    """A user's take-off point (local plan ``(2,)``) on the ground, or a one-line error."""
    xy = np.asarray(xy, dtype=float).reshape(1, 2)
    if not shapely.contains_xy(area, xy[:, 0], xy[:, 1])[0]:
        raise InputError(f"{what} is outside the site (or its zone); give a point inside it")
    if zone.outside_flyable(np.column_stack([xy, [0.0]]))[0]:
        raise InputError(
            f"{what} is outside the area the data covers (less the margin); give a point inside it, or a {{flight_area}}"
        , param="flight_area")
    if not _column_clear(zone, xy, height)[0]:
        raise InputError(
            f"{what} is inside, under or next to a building or another obstacle the inputs show (a tree, a mast: "
            "within the safe-flying zone); move it to open ground"
        )
    return np.array([xy[0, 0], xy[0, 1], float(zone.ground.height_at(xy[:, 0], xy[:, 1])[0])])
