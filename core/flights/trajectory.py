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

from dataclasses import dataclass, field

import numpy as np
import shapely

from ..drones import Drone
from ..errors import InputError
from ..site.routing import (
    CLIMB,
    DETOUR,
    LAND,
    RETURN,
    TAKEOFF,
    TRANSIT,
    VIEW,
    FlightArea,
    RouteError,
    across_gap_error,
    buildings_only,
    chain,
    column_clear,
    flyable_area,
    leg,
    plan_route,
    reachable,
    route_around,
    safe_height_over,
    same_part,
)
from ..site.safezone import SafeZone

__all__ = [
    "FlightOptions",
    "Flight",
    "build_flights",
    "flight_statistics",
    "flight_timing",
    "turn_time",
    "view_angles",
    "DEFAULT_SHOT_S",
    "interpolated_images",
    "choose_takeoff",
    "validate_takeoff",
    "respace",
]



#: hover at each view (s) where the views are not shot on the move and no shot time is given:
#: a flight without a camera's exposure and GSD (:attr:`FlightOptions.on_the_move`) stops this
#: long at every view, as every flight did before shots on the move
DEFAULT_SHOT_S = 2.0


@dataclass(frozen=True)
class FlightOptions:
    #: horizontal speed (m/s); None = the drone's cruise speed
    speed: float | None = None
    #: seconds between interpolated photos on survey legs (paper: 3 s at 5 m/s)
    photo_interval_s: float = 3.0
    #: hover at every view for the gimbal to settle and the shot (s); None = shoot on the move
    #: (:attr:`on_the_move`): fly through each view at :meth:`through_speed` and hover only
    #: where the turn to the next view, or the camera's least interval, needs it
    shot_time_s: float | None = None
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
    #: the camera's exposure time (s; ``--exposure-s``, else the camera preset's) and the GSD
    #: (m/px) at the views' distance: the speed through a view (:meth:`through_speed`); None
    #: (no camera known) = stop :data:`DEFAULT_SHOT_S` at every view
    exposure_s: float | None = None
    gsd_m: float | None = None
    #: the largest motion blur of a photo shot on the move (pixels)
    blur_px: float = 0.5
    #: the least time between two photos (s): the camera's
    min_interval_s: float = 1.0

    def __post_init__(self) -> None:
        if self.shot_time_s is not None and not self.shot_time_s >= 0:
            raise InputError(f"{{shot_time}} must be >= 0 s, got {self.shot_time_s}", param="shot_time")
        if self.exposure_s is not None and not 0 < self.exposure_s < 60:
            raise InputError(f"{{exposure_s}} must be in (0, 60) s, got {self.exposure_s}", param="exposure_s")

    @property
    def on_the_move(self) -> bool:
        """Views are shot on the move: no shot time given, and an exposure and GSD known."""
        return self.shot_time_s is None and self.exposure_s is not None and self.gsd_m is not None

    @property
    def hold_s(self) -> float:
        """The hover at every view when not :attr:`on_the_move` (s)."""
        return DEFAULT_SHOT_S if self.shot_time_s is None else float(self.shot_time_s)

    def through_speed(self, cruise: float) -> float:
        """Speed (m/s) through a view: ``min(cruise, blur_px * GSD / exposure)``, the fastest
        speed whose motion blur in one exposure stays within ``blur_px`` pixels; ``cruise``
        when the views are not shot on the move.

        Examples
        --------
        An M3E (1/1000 s) at 27.5 m, GSD 7.35 mm: 3.68 m/s, below its 5 m/s cruise:

        >>> FlightOptions(exposure_s=0.001, gsd_m=0.00735).through_speed(5.0)
        3.675
        >>> FlightOptions(shot_time_s=2.0, exposure_s=0.001, gsd_m=0.00735).through_speed(5.0)
        5.0
        """
        if not self.on_the_move:
            return float(cruise)
        return float(min(cruise, self.blur_px * self.gsd_m / self.exposure_s))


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
    #: speed (m/s) of the leg from each waypoint to the next (the last: 0); None = the cruise
    #: speed everywhere (a flight from before shots on the move)
    speed: np.ndarray | None = None
    #: hover (s) at each waypoint before its shot
    hold: np.ndarray | None = None
    #: the views are shot on the move (:attr:`FlightOptions.on_the_move`): a view without a
    #: hover is flown through, and every hover is for a turn (or the camera's least interval);
    #: else every view stops for its hover, the shot time
    on_the_move: bool = False
    #: planned time (s from the take-off) at which each waypoint is reached
    arrive_s: np.ndarray | None = None

    @property
    def through(self) -> np.ndarray:
        """``(m,)`` bool: the views flown through without stopping."""
        hold = np.zeros(len(self.path)) if self.hold is None else np.asarray(self.hold)
        return (self.kind == VIEW) & (hold <= 0) & bool(self.on_the_move)

    @property
    def length_m(self) -> float:
        return float(np.linalg.norm(np.diff(self.path, axis=0), axis=1).sum())

    @property
    def view_ids(self) -> np.ndarray:
        return self.view[self.view >= 0]




def _leg_times(path: np.ndarray, speed: float, drone: Drone) -> np.ndarray:
    d = np.diff(path, axis=0)
    horiz = np.hypot(d[:, 0], d[:, 1]) / speed
    up = np.clip(d[:, 2], 0.0, None) / drone.climb_speed
    down = np.clip(-d[:, 2], 0.0, None) / drone.descent_speed
    return horiz + up + down


def view_angles(direction: np.ndarray) -> np.ndarray:
    """Heading (degrees clockwise from north) and gimbal pitch (degrees, negative down) of unit
    viewing directions, to 0.001° as the mission files hold them.

    Parameters
    ----------
    direction : (n, 3) float
        unit viewing directions

    Returns
    -------
    (n, 2) float
        heading in [0, 360) and pitch

    Examples
    --------
    >>> view_angles(np.array([[0.0, 1.0, 0.0], [1.0, 0.0, -1.0]]) / np.array([[1.0], [2 ** 0.5]])).tolist()
    [[0.0, 0.0], [90.0, -45.0]]
    """
    d = np.asarray(direction, dtype=float).reshape(-1, 3)
    heading = np.round(np.degrees(np.arctan2(d[:, 0], d[:, 1])) % 360.0, 3) % 360.0
    pitch = np.round(np.degrees(np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1]))), 3)
    return np.column_stack([heading, pitch])


def turn_time(a: np.ndarray, b: np.ndarray, drone: Drone) -> np.ndarray:
    """Seconds to turn from view angles ``a`` to ``b`` (``(..., 2)`` heading, pitch in degrees):
    the aircraft's heading (the shorter way round) at ``drone.yaw_rate_dps`` and the gimbal's
    pitch at ``drone.gimbal_rate_dps``, both at once.

    Parameters
    ----------
    a, b : (..., 2) float
        heading and pitch (degrees) before and after
    drone : Drone
        its turn rates

    Returns
    -------
    (...,) float
        seconds

    Examples
    --------
    >>> from ovp_planner.core.drones import drone_preset
    >>> turn_time(np.array([350.0, -10.0]), np.array([20.0, -40.0]), drone_preset("M3E")).tolist()
    1.0
    """
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    dh = np.abs((b[..., 0] - a[..., 0] + 180.0) % 360.0 - 180.0)
    dp = np.abs(b[..., 1] - a[..., 1])
    return np.maximum(dh / drone.yaw_rate_dps, dp / drone.gimbal_rate_dps)


def flight_timing(path: np.ndarray, kind: np.ndarray, view: np.ndarray, angles: np.ndarray | None, cruise: float,
                  drone: Drone, opts: FlightOptions):
    """Leg speeds, leg times and hovers of a flight's waypoints.

    Shooting on the move (:attr:`FlightOptions.on_the_move`): a leg that starts or ends at a view
    is flown at the through speed (:meth:`FlightOptions.through_speed`), so that every photo's
    motion blur stays within ``blur_px``; a leg between two views whose time is shorter than the
    camera's least interval is flown slower (down to the drone's least speed); and a view gets a
    hover only for what the flight before it leaves undone: the turn from the previous view's
    heading and pitch (:func:`turn_time`), or the rest of the camera's least interval.  The
    first view of a flight gets none: the aircraft turns during the take-off and transit.
    Otherwise every leg is flown at ``cruise`` and every view hovers :attr:`FlightOptions.hold_s`.

    A leg's time is its horizontal length at its speed plus its climb and descent at the
    drone's vertical speeds; a leg at a view's through speed takes at least its 3D length at it.

    Parameters
    ----------
    path : (m, 3) float
    kind : (m,) object
    view : (m,) int
        the view of each ``view`` waypoint (indexes ``angles``), else -1
    angles : (n, 2) float or None
        heading and pitch of every view (:func:`view_angles`); None = no turns counted
    cruise : float
        the cruise speed (m/s)
    drone : Drone
    opts : FlightOptions

    Returns
    -------
    speed : (m,) float
        speed of the leg from each waypoint to the next (the last: 0)
    leg_s : (m - 1,) float
        time of each leg
    hold : (m,) float
        hover at each waypoint (s): for a turn or the camera's interval shooting on the move,
        else the shot time

    Examples
    --------
    Three views 4 m apart, the third facing 90° away: through at 3.675 m/s, a hover at the third
    for the 3 s turn less the 1.09 s leg:

    >>> from ovp_planner.core.drones import drone_preset
    >>> path = np.array([[0, 0, 0], [0, 0, 30], [0, 4, 30], [0, 8, 30], [0, 12, 30], [0, 0, 30], [0, 0, 0.0]])
    >>> kind = np.array(["takeoff", "climb", "view", "view", "view", "return", "land"], dtype=object)
    >>> angles = np.array([[90.0, 0.0], [90.0, 0.0], [180.0, 0.0]])
    >>> opts = FlightOptions(exposure_s=0.001, gsd_m=0.00735)
    >>> speed, leg_s, hold = flight_timing(path, kind, np.array([-1, -1, 0, 1, 2, -1, -1]), angles, 5.0,
    ...                                          drone_preset("M3E"), opts)
    >>> speed.round(3).tolist(), hold.round(2).tolist()
    ([5.0, 3.675, 3.675, 3.675, 3.675, 5.0, 0.0], [0.0, 0.0, 0.0, 0.0, 1.91, 0.0, 0.0])
    >>> hold.nonzero()[0].tolist(), round(float(leg_s.sum() + hold.sum()), 2)
    ([4], 18.44)
    """
    path = np.asarray(path, dtype=float)
    m = len(path)
    is_view = np.asarray(kind == VIEW) if m else np.zeros(0, bool)
    hold = np.zeros(m)
    speed = np.full(m, float(cruise))
    if m:
        speed[-1] = 0.0
    d = np.diff(path, axis=0)
    length = np.linalg.norm(d, axis=1)
    horiz = np.hypot(d[:, 0], d[:, 1])
    vert = np.clip(d[:, 2], 0.0, None) / drone.climb_speed + np.clip(-d[:, 2], 0.0, None) / drone.descent_speed
    if not opts.on_the_move:
        hold[is_view] = opts.hold_s
        return speed, horiz / cruise + vert, hold
    v = opts.through_speed(cruise)
    near_view = is_view[:-1] | is_view[1:]
    speed[:-1][near_view] = v
    # a direct leg between two views shorter in time than the camera's least interval: slower
    short = is_view[:-1] & is_view[1:] & (length > 0)
    slow = np.where(short, length / opts.min_interval_s, np.inf)
    speed[:-1] = np.where(short & (slow < speed[:-1]), np.maximum(slow, drone.min_speed), speed[:-1])
    with np.errstate(divide="ignore", invalid="ignore"):
        # near a view the speed is a limit on the 3D speed (the blur's), elsewhere the drone's
        # horizontal and vertical speeds as without shots on the move
        leg_s = np.maximum(horiz / speed[:-1] + vert, np.where(near_view & (length > 0), length / speed[:-1], 0.0))
    vi = np.flatnonzero(is_view)
    if len(vi) > 1:
        t_at = np.concatenate([[0.0], np.cumsum(leg_s)])
        travel = t_at[vi[1:]] - t_at[vi[:-1]]
        # views closer than min_spacing are one station in every format (missions.model
        # STATION_M): shot from the same spot, with no travel between them
        station = (vi[1:] == vi[:-1] + 1) & (length[vi[:-1]] < opts.min_spacing)
        travel = np.where(station, 0.0, travel)
        need = np.full(len(vi) - 1, opts.min_interval_s)
        if angles is not None:
            ang = np.asarray(angles, dtype=float)[np.asarray(view)[vi]]
            need = np.maximum(need, turn_time(ang[:-1], ang[1:], drone))
        wait = np.maximum(need - travel, 0.0)
        hold[vi[1:]] = np.round(wait, 3)
    return speed, leg_s, hold


def interpolated_images(length_m, speed: float, interval_s: float):
    """Photos taken every ``interval_s`` seconds at ``speed`` over legs of ``length_m`` (floor per leg).

    Parameters
    ----------
    length_m : (k,) float
        leg lengths (m)
    speed : float
        horizontal speed (m/s)
    interval_s : float
        seconds between photos

    Returns
    -------
    (k,) int64
        photos per leg

    Examples
    --------
    >>> interpolated_images([10.0, 100.0, 15.0], 5.0, 3.0).tolist()
    [0, 6, 1]
    """
    step = speed * interval_s
    return np.floor(np.asarray(length_m, dtype=float) / step + 1e-9).astype(np.int64)


def _out_and_back(zone: SafeZone, takeoff: np.ndarray, view: np.ndarray, opts: FlightOptions, back: bool,
                  area: FlightArea | None = None, drone: Drone | None = None):
    """Waypoints and kinds from the take-off point to a view (or back), ground to ground: over
    every obstacle along the plan route, or (with ``drone``, where it is faster) round the
    obstacles that reach above the view at the view's height (:func:`_around_out_and_back`)."""
    pts, kinds = _over_out_and_back(zone, takeoff, view, opts, back, area)
    if drone is None:
        return pts, kinds
    z_over = float(pts[1, 2]) if not back else float(pts[-2, 2])
    if z_over <= max(view[2], takeoff[2] + zone.min_agl) + opts.clearance:
        return pts, kinds  # the way over is no higher than the view: nothing to go round
    other = _around_out_and_back(zone, takeoff, view, opts, back, area)
    if other is None:
        return pts, kinds
    speed = float(opts.speed if opts.speed is not None else drone.cruise_speed)

    def seconds(p):
        full = np.vstack([p, view[None]]) if not back else np.vstack([view[None], p])
        return float(_leg_times(full, speed, drone).sum())

    return other if seconds(other[0]) < seconds(pts) else (pts, kinds)


def _around_out_and_back(zone: SafeZone, takeoff: np.ndarray, view: np.ndarray, opts: FlightOptions, back: bool,
                         area: FlightArea | None = None):
    """:func:`_out_and_back` round the tall obstacles: up at the take-off point to the view's
    height (at least min AGL), along :func:`~ovp_planner.core.site.routing.route_around` at
    that height, to the view (and the same back); None where no such route is clear."""
    z = max(float(view[2]), float(takeoff[2]) + zone.min_agl)
    a, b = (view, takeoff) if back else (takeoff, view)
    corners = route_around(zone, area, a, b, z, opts.clearance)
    if corners is None:
        return None
    above = np.array([takeoff[0], takeoff[1], z])
    at_view = [np.array([view[0], view[1], z])] if z > view[2] + 1e-9 else []
    if back:
        mid = np.vstack([*at_view, corners]) if at_view else corners
        pts = np.vstack([mid, above[None], takeoff[None]])
        kinds = [RETURN] * len(mid) + [RETURN, LAND]
        path = np.vstack([view[None], pts])
        flown = path[:-1]  # the vertical landing leg is checked against the buildings only
    else:
        mid = np.vstack([corners, *at_view]) if at_view else corners
        pts = np.vstack([takeoff[None], above[None], mid])
        kinds = [TAKEOFF, CLIMB] + [TRANSIT] * len(mid)
        path = np.vstack([pts, view[None]])
        flown = path[1:]
    if not buildings_only(zone).segments_clear(takeoff[None], above[None])[0]:
        return None
    if len(flown) > 1:
        if not zone.segments_clear(flown[:-1], flown[1:]).all():
            return None
        if area is not None and not area.segments_inside(flown[:-1], flown[1:]).all():
            return None
    return pts, kinds


def _over_out_and_back(zone: SafeZone, takeoff: np.ndarray, view: np.ndarray, opts: FlightOptions, back: bool,
                       area: FlightArea | None = None):
    """:func:`_out_and_back` over every obstacle along the plan route: up at the take-off point
    above all of them, across at that height, to the view (and the same back)."""
    a, b = (view, takeoff) if back else (takeoff, view)
    corners = plan_route(zone, area, a, b)
    if corners is None:
        raise across_gap_error(f"between the take-off point and the view at ({view[0]:.1f}, {view[1]:.1f}, {view[2]:.1f})")
    xy = np.vstack([a[None, :2], corners, b[None, :2]])
    over = max(safe_height_over(zone, xy[k], xy[k + 1]) for k in range(len(xy) - 1))
    z = max(over + opts.clearance, takeoff[2] + zone.min_agl)
    above = np.array([takeoff[0], takeoff[1], z])
    ground_zone = buildings_only(zone)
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
        mid = chain(zone, np.vstack([view[None], lifted, above[None]]), opts.clearance, area)
        pts = np.vstack([mid, above[None], takeoff[None]])
        return pts, [RETURN] * len(mid) + [RETURN, LAND]
    mid = chain(zone, np.vstack([above[None], lifted, view[None]]), opts.clearance, area)
    pts = np.vstack([takeoff[None], above[None], mid])
    return pts, [TAKEOFF, CLIMB] + [TRANSIT] * len(mid)


def build_flights(
    view_pos: np.ndarray, order: np.ndarray, takeoff: np.ndarray, zone: SafeZone, drone: Drone,
    options: FlightOptions | None = None, zone_id: int = 1, subzone_id: int = 1, first_flight_id: int = 1,
    area: FlightArea | None = None, skipped: list | None = None, angles: np.ndarray | None = None,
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
    zone : SafeZone
    drone : Drone
        speeds, battery and reserve
    options : FlightOptions, optional
    zone_id, subzone_id : int
        the flights' zone and sub-zone
    first_flight_id : int
        id of the first flight; the others count up
    area : FlightArea, optional
        plan polygon the flights stay in (the zone's flight area; default the safe zone's
        flyable area): legs leaving it are routed through its interior.  The take-off point
        and the views should lie inside it.
    skipped : list, optional
        gets the views of ``order`` no flight can reach (under an overhang with no open sky
        within :data:`ESCAPE_REACH` at their height, :func:`reachable`): they are left out
        of the flights, never a reason to refuse the tour.  The view planner keeps no such view.
    angles : (n, 2) float, optional
        heading and pitch of each view (:func:`view_angles`): shooting on the move, a view
        hovers where the turn from the previous view takes longer than the leg
        (:func:`flight_timing`); None = no turns counted

    Returns
    -------
    list of Flight

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> site = build_site(SiteInputs(footprints=fp), view_distance=30.0)
    >>> zone = site.zone
    >>> views = np.array([[-30.0, 0, 15], [0, -25, 15], [30, 0, 15], [0, 25, 15]])
    >>> from ovp_planner.core.drones import drone_preset
    >>> flights = build_flights(views, np.arange(4), np.array([-40.0, 0, 0]), zone, drone_preset("M300"))
    >>> len(flights), flights[0].kind.tolist()
    (1, ['takeoff', 'climb', 'view', 'view', 'view', 'view', 'return', 'land'])
    >>> flights[0].view_ids.tolist(), round(flights[0].length_m, 1)
    ([0, 1, 2, 3], 198.9)
    """
    opts = options or FlightOptions()
    if area is None:
        area = flyable_area(zone)
    speed = float(opts.speed if opts.speed is not None else drone.cruise_speed)
    if opts.on_the_move and opts.through_speed(speed) < drone.min_speed:
        raise InputError(
            f"the speed through a view for a blur of {opts.blur_px:g} px, {opts.through_speed(speed):.2f} m/s at "
            f"{opts.exposure_s:g} s, is below {drone.name}'s least speed {drone.min_speed:g} m/s; give a shorter "
            "{exposure_s} or a {shot_time} to hover at every view", param="exposure_s")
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
        extra = np.zeros((0, 3)) if ok[k] else leg(zone, pts[k], pts[k + 1], opts.clearance, area)
        piece = np.vstack([pts[k][None], extra, pts[k + 1][None]])
        legs.append((extra, float(_leg_times(piece, speed, drone).sum()), len(extra) + _splits(piece, opts)))
    # The survey's leg times and hovers along the whole tour, once (flight_timing): step[k] from
    # tour view k to k + 1, hover[k] at view k when the flight comes from view k - 1
    step, hover, changes = _tour_timing(pts, legs, None if angles is None else np.asarray(angles)[order], speed, drone,
                                        opts)
    first_hold = 0.0 if opts.on_the_move else opts.hold_s
    # shots on the move: the speed changes (MAVLink DO_CHANGE_SPEED items) at the views and
    # detours where the leg speed changes, one after the climb and one after the return
    moving = 2 * int(opts.on_the_move)

    def piece_s(points, kinds) -> float:
        return float(flight_timing(points, np.array(kinds, dtype=object), np.full(len(points), -1), None, speed,
                                   drone, opts)[1].sum())

    flights: list[Flight] = []
    i = 0
    while i < len(order):
        out_p, out_k = _out_and_back(zone, takeoff, pts[i], opts, back=False, area=area, drone=drone)
        t_out = piece_s(np.vstack([out_p, pts[i][None]]), list(out_k) + [VIEW])
        survey = first_hold
        n_wp = len(out_p) + 1
        # mission items so far: take-off, return and landing, the way out, the first view
        n_it = (opts.items_fixed + len(out_p) + _splits(np.vstack([out_p, pts[i][None]]), opts) + opts.items_per_view
                + moving + int(changes[i]))
        best = None
        over_wp = False
        j = i
        while j < len(order) and (opts.max_views is None or j - i < opts.max_views):
            back_p, back_k = _out_and_back(zone, takeoff, pts[j], opts, back=True, area=area, drone=drone)
            t_back = piece_s(np.vstack([pts[j][None], back_p]), [VIEW] + list(back_k))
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
                survey += step[j] + hover[j + 1]
                n_wp += len(legs[j][0]) + 1
                n_it += legs[j][2] + opts.items_per_view + int(changes[j + 1])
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
        fpath = _stations(fpath, fkind, opts.min_spacing)
        fspeed, fleg, fhold = flight_timing(fpath, fkind, fview, angles, speed, drone, opts)
        f = Flight(zone_id, subzone_id, first_flight_id + len(flights), fpath, fkind, fview,
                   float(fleg.sum() + fhold.sum()), speed=fspeed, hold=fhold, on_the_move=opts.on_the_move,
                   arrive_s=np.concatenate([[0.0], np.cumsum(fleg + fhold[:-1])]))
        f.stats = flight_statistics(f, speed, opts.photo_interval_s)
        flights.append(f)
        i = j + 1
    return flights


def _stations(path: np.ndarray, kind: np.ndarray, gap: float) -> np.ndarray:
    """``path`` with each view closer than ``gap`` to the view before it moved onto that view's
    position, in flight order (the rule of ``missions.model``'s one-station merge, so that a
    flight's path, its timing and its missions hold the same waypoints): such views are shot
    from one station, standing."""
    path = path.copy()
    for k in range(1, len(path)):
        if kind[k] == VIEW and kind[k - 1] == VIEW and np.linalg.norm(path[k] - path[k - 1]) < gap:
            path[k] = path[k - 1]
    return path


def _tour_timing(pts: np.ndarray, legs: list, angles: np.ndarray | None, speed: float, drone: Drone,
                 opts: FlightOptions) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Seconds from each tour view to the next (``(k - 1,)``, detours included), the hover at
    each view coming from the one before (``(k,)``), and the speed changes (MAVLink
    ``DO_CHANGE_SPEED`` items) at each view and the detours after it (``(k,)``), by
    :func:`flight_timing` on the whole tour."""
    if not len(pts):
        return np.zeros(0), np.zeros(0), np.zeros(0, dtype=np.int64)
    parts, kinds, views = [pts[:1]], [VIEW], [0]
    for k, (extra, _, _) in enumerate(legs):
        parts += [extra, pts[k + 1][None]]
        kinds += [DETOUR] * len(extra) + [VIEW]
        views += [-1] * len(extra) + [k + 1]
    kind = np.array(kinds, dtype=object)
    v, leg_s, hold = flight_timing(np.vstack(parts), kind, np.array(views), angles, speed, drone, opts)
    vi = np.flatnonzero(kind == VIEW)
    t_at = np.concatenate([[0.0], np.cumsum(leg_s)])
    change = np.zeros(len(kind), dtype=np.int64)
    change[1:-1] = np.abs(v[1:-1] - v[:-2]) > 1e-6
    per_view = np.add.reduceat(change, vi)
    return t_at[vi[1:]] - t_at[vi[:-1]], hold[vi], per_view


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

    Parameters
    ----------
    zone : SafeZone
    path : (m, 3) float
        waypoints (local)
    kind : (m,) object
        what each waypoint is
    view : (m,) int
        the view of each ``view`` waypoint, else -1
    gap : float
        the least distance (m) between consecutive waypoints
    area : FlightArea, optional
        where lifted points must stay

    Returns
    -------
    path : (k, 3) float
    kind : (k,) object
    view : (k,) int

    Examples
    --------
    A detour 0.3 m from its view is dropped:

    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> site = build_site(SiteInputs(footprints=fp), view_distance=30.0)
    >>> zone = site.zone
    >>> path = np.array([[-40, 0, 0], [-40, 0, 15], [-30, 0, 15], [-30, 0.3, 15], [-40, 0, 15], [-40, 0, 0.0]])
    >>> kind = np.array(["takeoff", "climb", "view", "detour", "return", "land"], dtype=object)
    >>> path, kind, view = respace(zone, path, kind, np.array([-1, -1, 0, -1, -1, -1]))
    >>> kind.tolist(), len(path)
    (['takeoff', 'climb', 'view', 'return', 'land'], 5)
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
    """Length, time, view and interpolated images of one flight (the paper's Table 7 columns).

    Parameters
    ----------
    f : Flight
    speed : float
        horizontal speed (m/s) of the interpolated photos
    photo_interval_s : float
        seconds between interpolated photos (on the survey legs only: from the first view to
        the last)

    Returns
    -------
    dict
        ``length_m``, ``time_min`` split into ``flying_min`` (on the legs), ``hovering_min``
        (the shot time at every view, :attr:`FlightOptions.shot_time_s`) and ``turning_min``
        (hovers shooting on the move: where a turn or the camera's interval needs one),
        ``view_images``, ``interpolated_images`` and ``recorded_images``

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> site = build_site(SiteInputs(footprints=fp), view_distance=30.0)
    >>> zone = site.zone
    >>> views = np.array([[-30.0, 0, 15], [0, -25, 15], [30, 0, 15], [0, 25, 15]])
    >>> from ovp_planner.core.drones import drone_preset
    >>> flight = build_flights(views, np.arange(4), np.array([-40.0, 0, 0]), zone, drone_preset("M300"))[0]
    >>> flight_statistics(flight, 5.0, 3.0)
    {'length_m': 198.86, 'time_min': 0.81, 'flying_min': 0.67, 'hovering_min': 0.13, 'turning_min': 0.0, 'view_images': 4, 'interpolated_images': 6, 'recorded_images': 10}
    """
    seg = np.linalg.norm(np.diff(f.path, axis=0), axis=1)
    # Interpolated photos run on the survey legs only: from a view to the next one
    # (detours between them included), not on take-off, transit and return.
    vi = np.nonzero(f.view >= 0)[0]
    survey = np.zeros(len(seg), dtype=bool)
    if len(vi) > 1:
        survey[vi[0] : vi[-1]] = True
    interp = int(interpolated_images(seg[survey], speed, photo_interval_s).sum())
    n_views = int(len(vi))
    held = 0.0 if f.hold is None else float(np.sum(f.hold))
    turning, hovering = (held, 0.0) if f.on_the_move else (0.0, held)
    return {
        "length_m": round(float(seg.sum()), 2),
        "time_min": round(f.time_s / 60.0, 2),
        "flying_min": round((f.time_s - turning - hovering) / 60.0, 2),
        "hovering_min": round(hovering / 60.0, 2),
        "turning_min": round(turning / 60.0, 2),
        "view_images": n_views,
        "interpolated_images": interp,
        "recorded_images": n_views + interp,
    }


def choose_takeoff(zone: SafeZone, area, view_xy: np.ndarray, spacing: float = 5.0, height: float = 300.0) -> np.ndarray:
    """An open-ground take-off point inside ``area`` (a plan polygon), nearest the views' centre.

    Open ground: the column from the ground to ``height`` above it is clear of the safe-flying
    zone of every building and obstacle (trees, masts), inside the flyable area.

    Parameters
    ----------
    zone : SafeZone
    area : shapely.Polygon or shapely.MultiPolygon
        where the point may be (local plan)
    view_xy : (n, 2) float
        plan positions of the views
    spacing : float
        the candidates' grid (m)
    height : float
        height (m) of the column that must be clear

    Returns
    -------
    (3,) float
        local coordinates on the ground

    Raises
    ------
    InputError
        when no candidate is on open ground

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> site = build_site(SiteInputs(footprints=fp), view_distance=30.0)
    >>> zone = site.zone
    >>> views = np.array([[-30.0, 0, 15], [0, -25, 15], [30, 0, 15], [0, 25, 15]])
    >>> takeoff = choose_takeoff(zone, zone.flyable, views[:, :2])
    >>> takeoff.round(2).tolist()
    [2.11, 12.11, 0.0]
    """
    minx, miny, maxx, maxy = area.bounds
    xs = np.arange(minx + spacing / 2, maxx, spacing)
    ys = np.arange(miny + spacing / 2, maxy, spacing)
    X, Y = np.meshgrid(xs, ys)
    xy = np.column_stack([X.ravel(), Y.ravel()])
    xy = xy[shapely.contains_xy(area, xy[:, 0], xy[:, 1])]
    if len(xy):
        xy = xy[column_clear(zone, xy, height)]
    if not len(xy):
        raise InputError("no open ground for a take-off point in the zone; give one with {takeoff}", param="takeoff")
    c = np.asarray(view_xy, dtype=float).mean(axis=0) if len(view_xy) else np.array(area.centroid.coords[0])
    best = xy[np.argmin(np.hypot(xy[:, 0] - c[0], xy[:, 1] - c[1]))]
    return np.array([best[0], best[1], float(zone.ground.height_at([best[0]], [best[1]])[0])])


def validate_takeoff(zone: SafeZone, area, xy, height: float = 300.0, what: str = "take-off point") -> np.ndarray:
    """A user's take-off point (local plan ``(2,)``) on the ground, or a one-line error.

    Parameters
    ----------
    zone : SafeZone
    area : shapely.Polygon or shapely.MultiPolygon
        where the point may be (local plan)
    xy : (2,) float
        the point (local plan)
    height : float
        height (m) of the column above it that must be clear of the safe-flying zone
    what : str
        what the point is, for the messages

    Returns
    -------
    (3,) float
        local coordinates on the ground

    Raises
    ------
    InputError
        when the point is outside ``area`` or the flyable area, or not on open ground

    Examples
    --------
    >>> import numpy as np, shapely
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> site = build_site(SiteInputs(footprints=fp), view_distance=30.0)
    >>> zone = site.zone
    >>> validate_takeoff(zone, zone.flyable, (-40.0, 0.0)).tolist()
    [-40.0, 0.0, 0.0]
    >>> validate_takeoff(zone, zone.flyable, (0.0, 0.0))
    Traceback (most recent call last):
        ...
    ovp_planner.core.errors.InputError: take-off point is inside, under or next to a building ...
    """
    xy = np.asarray(xy, dtype=float).reshape(1, 2)
    if getattr(zone, "no_fly", None) is not None:
        from ..site.nofly import check_takeoffs

        check_takeoffs(zone.no_fly, [xy[0]], float(zone.margin))
    if not shapely.contains_xy(area, xy[:, 0], xy[:, 1])[0]:
        raise InputError(f"{what} is outside the site (or its zone); give a point inside it")
    if zone.outside_flyable(np.column_stack([xy, [0.0]]))[0]:
        raise InputError(
            f"{what} is outside the area the data covers (less the margin); give a point inside it, or a {{flight_area}}"
        , param="flight_area")
    if not column_clear(zone, xy, height)[0]:
        raise InputError(
            f"{what} is inside, under or next to a building or another obstacle the inputs show (a tree, a mast: "
            "within the safe-flying zone); move it to open ground"
        )
    return np.array([xy[0, 0], xy[0, 1], float(zone.ground.height_at(xy[:, 0], xy[:, 1])[0])])
