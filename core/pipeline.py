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

from .progress import as_progress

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

    views: object
    flights: object | None = None
    timings: dict = field(default_factory=dict)


def safety_audit(site, fplan, view_plan=None, log: Callable[[str, bool], None] | None = None) -> dict:
    """Audit ``fplan``'s flights (:mod:`.audit`) into ``fplan.report["safety"]``, with what the
    data extent cost ``view_plan``'s views; ``log(line, ok)`` gets the one-line summary.

    Raises :class:`~.audit.SafetyError` when the audit fails.
    """
    from .audit import audit_flights, audit_line, check_audit, extent_effect

    safety = audit_flights(site.zone, fplan.flights)
    if view_plan is not None:
        safety["extent"] = extent_effect(site.zone, view_plan)
    fplan.report["safety"] = safety
    if log is not None:
        log(audit_line(safety), bool(safety["ok"]))
    check_audit(safety)
    return safety


def plan_site(site, view_options, flight_options=None, progress=None,
              log: Callable[[str, bool], None] | None = None) -> SitePlan:
    """Optimised views of ``site`` and, with ``flight_options`` (a
    :class:`~.plan.FlightPlanOptions`), their zones and flights, audited for safety; views the
    flight planner moved to keep the drones apart are evaluated again where they are flown.

    ``progress`` is a callback of 0..100; ``log(line, ok)`` gets the audit's line.
    """
    from .planviews import plan_views, reevaluate

    prog = as_progress(progress)
    timings: dict[str, float] = {}
    t = time.perf_counter()
    plan = plan_views(site, view_options, prog.sub(0.0, 0.95 if flight_options is not None else 1.0))
    timings["plan_views"] = round(time.perf_counter() - t, 3)
    if flight_options is None:
        return SitePlan(plan, None, timings)
    from .plan import plan_flights

    t = time.perf_counter()
    fplan = plan_flights(site, plan.views, flight_options, prog.sub(0.95, 1.0))
    timings["flights"] = round(time.perf_counter() - t, 3)
    t = time.perf_counter()
    # the safety audit, before anything is written: a violation ends the run here
    safety_audit(site, fplan, plan, log)
    timings["safety_audit"] = round(time.perf_counter() - t, 3)
    if fplan.views is not None:
        t = time.perf_counter()
        plan = reevaluate(site, plan, fplan.views, view_options.camera)
        timings["evaluate_flown"] = round(time.perf_counter() - t, 3)
    return SitePlan(plan, fplan, timings)
