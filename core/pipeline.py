"""The planning pipeline in one place: views, flights, the safety audit and the re-evaluation of
the flown views, in the order every front-end runs them (``ovp views`` / ``ovp plan`` /
``ovp demo`` and the Processing algorithms), so that none of them orchestrates on its own.

Nothing here writes files: the front-ends write the layers and missions of the result, and only
after :func:`plan_site` returned, so that a failed audit leaves no output.
"""

from __future__ import annotations

import time
from collections.abc import Callable
from dataclasses import dataclass, field

from .flights.audit import safety_audit
from .flights.planning import FlightPlan
from .progress import as_progress
from .views.planning import ViewPlan

__all__ = ["SitePlan", "plan_site", "safety_audit"]


@dataclass
class SitePlan:
    """What :func:`plan_site` made.

    Attributes
    ----------
    views : ViewPlan
        the optimised views, re-evaluated at their flown positions when the flights moved some
    flights : FlightPlan or None
        zones, sub-zones and flights (None for views only)
    timings : dict
        seconds per stage (``plan_views``, ``flights``, ``safety_audit``, ``evaluate_flown``)
    """

    views: ViewPlan
    flights: FlightPlan | None = None
    timings: dict = field(default_factory=dict)


def plan_site(site, view_options, flight_options=None, progress=None,
              log: Callable[[str, bool], None] | None = None, engine_options=None, existing=None) -> SitePlan:
    """Optimised views of ``site`` and, with ``flight_options``, their zones and flights,
    audited for safety; views the flight planner moved to keep the drones apart are evaluated
    again where they are flown.

    The stages, each run once: the initial views
    (:func:`~ovp_planner.core.views.planning.prepare_views`); with several drones (or the
    user's zones) the zones, on the initial views' estimated flight work, with the candidates
    moved into their zone's flight area (:func:`~ovp_planner.core.flights.planning.zone_site`);
    the views, each zone planned on its own (:func:`~ovp_planner.core.views.planning.plan_views`);
    the flights, which fly exactly those zones
    (:func:`~ovp_planner.core.flights.planning.plan_flights`); the safety audit. With one drone
    and no zones of the user's, the site is one zone for the views and the flights make their
    zone on the optimised views.

    Parameters
    ----------
    site : Site
    view_options : ViewPlanOptions
    flight_options : FlightPlanOptions, optional
        None: views only
    progress : Progress or callable, optional
        0..100
    log : callable, optional
        ``log(line, ok)`` gets the audit's line
    engine_options : EngineOptions, optional
        the engine the zones are planned on (:class:`~ovp_planner.core.parallel.EngineOptions`)
    existing : Views, optional
        a supplementary plan: the photos already taken
        (:func:`~ovp_planner.core.evaluation.score.existing_views`), fixed views of the plan;
        the views, zones and flights are those of the new views only, the levels those of both
        (``views.report["supplement"]`` holds the existing photos' own)

    Returns
    -------
    SitePlan
        ``flights`` None without ``flight_options``, or when ``existing`` leaves nothing to add
        (``views.views`` empty); ``timings`` holds the stages that ran

    Raises
    ------
    InputError
        what the stages refuse (:func:`~ovp_planner.core.views.planning.prepare_views`,
        :func:`~ovp_planner.core.views.planning.plan_views`,
        :func:`~ovp_planner.core.flights.planning.zone_site`,
        :func:`~ovp_planner.core.flights.planning.plan_flights`)
    SafetyError
        a flight that fails the safety audit (:func:`safety_audit`): nothing is returned to
        write

    Examples
    --------
    One 20 m x 10 m building, the M3E at 5 cm/px, in-process (no Dask cluster starts); views
    only, then views and flights for two drones:

    >>> import shapely
    >>> from ovp_planner.core.camera import camera_preset
    >>> from ovp_planner.core.drones import drone_preset
    >>> from ovp_planner.core.flights.planning import FlightPlanOptions
    >>> from ovp_planner.core.parallel import EngineOptions
    >>> from ovp_planner.core.site.build import SiteInputs, build_site
    >>> from ovp_planner.core.site.sources import Footprints
    >>> from ovp_planner.core.views.planning import ViewPlanOptions
    >>> fp = Footprints([shapely.box(-10, -5, 10, 5)], ["a"], {"height": [12.0]}, "EPSG:32633")
    >>> views = ViewPlanOptions(camera_preset("M3E"), gsd=0.05)
    >>> site = build_site(SiteInputs(footprints=fp), view_distance=views.resolved_distance())
    >>> engine = EngineOptions(workers=0)
    >>> only = plan_site(site, views, engine_options=engine)
    >>> len(only.views.views), only.flights, sorted(only.timings)
    (12, None, ['plan_views'])
    >>> lines = []
    >>> plan = plan_site(site, views, FlightPlanOptions(drone_preset("M3E"), n_drones=2),
    ...                  log=lambda line, ok: lines.append((line, ok)), engine_options=engine)
    >>> len(plan.views.views), len(plan.flights.flights), plan.views.report["zoning"]["zones"]
    (9, 2, 2)
    >>> plan.views.report["optimize"]["border_removed"]  # two zones kept views for their shared border
    3
    >>> sorted(plan.timings)
    ['flights', 'plan_views', 'safety_audit']
    >>> lines
    [('safety: 2 flights, ... - ok', True)]
    """
    from .parallel import Engine, EngineOptions
    from .views.planning import plan_views, prepare_views, reevaluate

    prog = as_progress(progress)
    timings: dict[str, float] = {}
    fopts = flight_options
    if fopts is not None and fopts.takeoffs and getattr(site, "no_fly", None) is not None:
        from .site.nofly import check_takeoffs

        # before any view is planned: a take-off in a no-fly zone is the user's to move
        check_takeoffs(site.no_fly, fopts.takeoffs, float(site.zone.margin), frame=site.model.frame)
    with Engine(engine_options or EngineOptions()) as engine:
        t = time.perf_counter()
        vprog = prog.sub(0.0, 0.9 if fopts is not None else 1.0)
        prepared = prepare_views(site, view_options, vprog, fixed=existing)
        zones = None
        if fopts is not None and (fopts.n_drones > 1 or fopts.user_zones is not None):
            from .flights.planning import zone_site

            zones = zone_site(site, prepared.init, fopts)
        plan = plan_views(site, view_options, vprog, zones=zones, engine=engine,
                          takeoffs=fopts.takeoffs if fopts is not None else None, prepared=prepared,
                          fixed=existing)
        timings["plan_views"] = round(time.perf_counter() - t, 3)
        if fopts is None or len(plan.views) == 0:  # views only, or nothing to add
            _no_fly_report(site, plan)
            return SitePlan(plan, None, timings)
        from .flights.planning import plan_flights

        t = time.perf_counter()
        fplan = plan_flights(site, plan.views, fopts, prog.sub(0.9, 0.95), engine=engine, zones=zones)
        timings["flights"] = round(time.perf_counter() - t, 3)
        t = time.perf_counter()
        # the safety audit, before anything is written: a violation ends the run here
        safety_audit(site, fplan, plan, log)
        timings["safety_audit"] = round(time.perf_counter() - t, 3)
        if fplan.views is not None:
            t = time.perf_counter()
            plan = reevaluate(site, plan, fplan.views, view_options.camera, engine)
            timings["evaluate_flown"] = round(time.perf_counter() - t, 3)
        _no_fly_report(site, plan)
        prog(1.0)
    return SitePlan(plan, fplan, timings)


def _no_fly_report(site, plan) -> None:
    """``plan.report["no_fly"]``: what the no-fly zones cost the coverage, on the flown views'
    levels (only with no-fly zones)."""
    if getattr(site, "no_fly", None) is not None:
        from .flights.audit import no_fly_effect

        plan.report["no_fly"] = no_fly_effect(site, plan)
