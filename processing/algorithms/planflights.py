"""``ovp:planflights``: views, zones per drone, sub-zones, tours and flights per battery
(OVP paper sections 2-3.4).

The zone and flight parameters (``DRONES`` ... ``SUBZONE_AREA``), their outputs and the run
shared with ``ovp:zones``, ``ovp:trajectories`` and ``ovp:fullpipeline`` are declared and read
once, by :class:`FlightParameters`, so the algorithms cannot drift.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

from qgis.core import (
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingOutputNumber,
    QgsProcessingParameterFeatureSink,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterFileDestination,
)
from qgis.PyQt.QtCore import QCoreApplication

from ...core.drones import DRONES
from ...core.errors import Cancelled, InputError
from .. import qgis_io
from ..compat import (
    SOURCE_VECTOR_LINE,
    SOURCE_VECTOR_POINT,
    SOURCE_VECTOR_POLYGON,
    WKB_LINESTRINGZ,
    WKB_MULTIPOLYGON,
    WKB_POINTZ,
    set_advanced,
)
from ..site_params import SiteParameterNames, SiteParameters, obstacles_summary, site_report
from ..view_params import (
    ViewParameterNames,
    ViewParameters,
    add_choice,
    add_number,
    optional_double,
    views_layer,
)
from .base import OvpAlgorithm

__all__ = [
    "PlanFlightsAlgorithm",
    "DRONE_CHOICES",
    "FlightParameterNames",
    "FlightParameters",
    "PlannedSite",
]

#: DRONE values: the core's presets (static strings: ``DRONE=M300`` in qgis_process)
DRONE_CHOICES = list(DRONES)
_DEFAULT_DRONE = "M300"


class FlightParameterNames:
    """The zone and flight parameter and output names as class constants (a mixin)."""

    DRONES = "DRONES"
    DRONE = "DRONE"
    ZONES = "ZONES"
    TAKEOFF = "TAKEOFF"
    ENDURANCE_MIN = "ENDURANCE_MIN"
    RESERVE_MIN = "RESERVE_MIN"
    SPEED = "SPEED"
    PHOTO_INTERVAL = "PHOTO_INTERVAL"
    SHOT_TIME = "SHOT_TIME"
    SUBZONE_AREA = "SUBZONE_AREA"
    ZONES_OUT = "ZONES_OUT"
    SUBZONES = "SUBZONES"
    FLIGHTS = "FLIGHTS"
    WAYPOINTS = "WAYPOINTS"
    VIEWS = "VIEWS"
    REPORT = "REPORT"
    FLIGHT_COUNT = "FLIGHT_COUNT"

    #: every zone and flight input, in dialog order
    FLIGHT_INPUTS = (
        DRONES, DRONE, ZONES, TAKEOFF, ENDURANCE_MIN, RESERVE_MIN, SPEED, PHOTO_INTERVAL,
        SHOT_TIME, SUBZONE_AREA,
    )
    #: those collapsed under "Advanced parameters"
    FLIGHT_ADVANCED = (ENDURANCE_MIN, RESERVE_MIN, SPEED, PHOTO_INTERVAL, SHOT_TIME, SUBZONE_AREA)
    #: the layers of ``ovp:planflights``, in dialog order
    FLIGHT_SINKS = (ZONES_OUT, SUBZONES, FLIGHTS, WAYPOINTS, VIEWS)


@dataclass
class PlannedSite:
    """What ``ovp:planflights`` computes before it writes anything.

    ``view_plan`` is the core ``ViewPlan``; ``options`` the ``FlightPlanOptions``; ``fplan``
    the ``FlightPlan``; ``timings`` seconds per step.
    """

    site: object
    view_plan: object
    options: object
    fplan: object
    timings: dict

    def report(self) -> dict:
        """The JSON report: the view report plus ``zones[]``, ``safety`` (the audit) and
        ``site`` (its obstacle model), timings of both."""
        report = dict(self.view_plan.report)
        report.update(self.fplan.report)
        report["site"] = site_report(self.site)
        report["timings_s"] = {**self.view_plan.report["timings_s"], **self.timings}
        return report


class FlightParameters(FlightParameterNames):
    """Declares the zone and flight parameters and outputs on an algorithm and reads them back.

    ``FlightParameters(alg).declare()`` in ``initAlgorithm`` (optionally only some of
    :attr:`FLIGHT_INPUTS`), ``declare_sinks(...)`` and ``declare_report()`` for the outputs;
    in ``processAlgorithm`` ``settings(...)``, ``zones_and_takeoffs(...)``, ``layers(...)``
    and ``write(...)``.  Parameters that were not declared read as the core's defaults.  Its
    strings are translated in the context ``FlightParameters``, shared by every algorithm.
    """

    def __init__(self, alg: QgsProcessingAlgorithm) -> None:
        self.alg = alg

    # The context is the class name, which is where pylupdate5 files ``self.tr()`` strings.
    def tr(self, string: str) -> str:
        return QCoreApplication.translate("FlightParameters", string)

    def _declared(self, name: str) -> bool:
        return self.alg.parameterDefinition(name) is not None

    # -----------------------------------------------------------------------------------------
    def declare(self, names=None, zones_description: str | None = None) -> None:
        """Add the flight parameters ``names`` (default: all of :attr:`FLIGHT_INPUTS`).

        ``zones_description`` replaces the label of ``ZONES`` (an algorithm that reads the
        zones of ``ovp:zones`` says so).
        """
        alg = self.alg
        wanted = set(self.FLIGHT_INPUTS if names is None else names)
        unknown = wanted - set(self.FLIGHT_INPUTS)
        if unknown:
            raise ValueError(f"not flight parameters: {sorted(unknown)}")

        def drones():
            add_number(alg, self.DRONES, self.tr("Number of drones (zones)"), 1, 0, integer=True)

        def drone():
            add_choice(alg, self.DRONE, self.tr("Drone"), DRONE_CHOICES, _DEFAULT_DRONE)

        def zones():
            alg.addParameter(
                QgsProcessingParameterFeatureSource(
                    self.ZONES,
                    zones_description or self.tr("Your own zones (polygons; empty: automatic)"),
                    [SOURCE_VECTOR_POLYGON],
                    optional=True,
                )
            )

        def takeoff():
            alg.addParameter(
                QgsProcessingParameterFeatureSource(
                    self.TAKEOFF, self.tr("Take-off points (one for all zones or one per zone)"),
                    [SOURCE_VECTOR_POINT], optional=True,
                )
            )

        declarations = {
            self.DRONES: drones,
            self.DRONE: drone,
            self.ZONES: zones,
            self.TAKEOFF: takeoff,
            self.ENDURANCE_MIN: lambda: add_number(
                alg, self.ENDURANCE_MIN, self.tr("Battery endurance (min; empty: the drone's)"),
                None, 0.0, optional=True,
            ),
            self.RESERVE_MIN: lambda: add_number(
                alg, self.RESERVE_MIN, self.tr("Battery reserve at landing (min; empty: the drone's)"),
                None, 0.0, optional=True,
            ),
            self.SPEED: lambda: add_number(
                alg, self.SPEED, self.tr("Cruise speed (m/s; empty: the drone's)"), None, 0.0,
                optional=True,
            ),
            self.PHOTO_INTERVAL: lambda: add_number(
                alg, self.PHOTO_INTERVAL, self.tr("Seconds between photos on survey legs"), 3.0, 0.0
            ),
            self.SHOT_TIME: lambda: add_number(
                alg, self.SHOT_TIME, self.tr("Hover per view for the shot (s)"), 2.0, 0.0
            ),
            self.SUBZONE_AREA: lambda: add_number(
                alg, self.SUBZONE_AREA, self.tr("Building footprint per sub-zone (m2)"), 20000.0, 0.0
            ),
        }
        for name in self.FLIGHT_INPUTS:
            if name in wanted:
                declarations[name]()
                if name in self.FLIGHT_ADVANCED:
                    set_advanced(alg.parameterDefinition(name))

    def declare_sinks(self, names) -> None:
        """Add the output layers ``names`` (of :attr:`FLIGHT_SINKS`), in dialog order."""
        labels = {
            self.ZONES_OUT: (self.tr("Zones"), SOURCE_VECTOR_POLYGON),
            self.SUBZONES: (self.tr("Sub-zones"), SOURCE_VECTOR_POLYGON),
            self.FLIGHTS: (self.tr("Flights"), SOURCE_VECTOR_LINE),
            self.WAYPOINTS: (self.tr("Waypoints"), SOURCE_VECTOR_POINT),
            self.VIEWS: (self.tr("Optimised views"), SOURCE_VECTOR_POINT),
        }
        for name in self.FLIGHT_SINKS:
            if name in names:
                label, kind = labels[name]
                self.alg.addParameter(QgsProcessingParameterFeatureSink(name, label, kind))

    def declare_report(self) -> None:
        """Add the optional JSON ``REPORT`` and the ``FLIGHT_COUNT`` output."""
        self.alg.addParameter(
            QgsProcessingParameterFileDestination(
                self.REPORT,
                self.tr("Report"),
                fileFilter=self.tr("JSON files (*.json)"),
                optional=True,
                createByDefault=False,
            )
        )
        self.alg.addOutput(QgsProcessingOutputNumber(self.FLIGHT_COUNT, self.tr("Number of flights")))

    # -----------------------------------------------------------------------------------------
    def positive(self, parameters, name, context, optional=False) -> float | None:
        """A number parameter that must be > 0 (``None`` when optional and empty)."""
        alg = self.alg
        value = (
            optional_double(alg, parameters, name, context)
            if optional
            else alg.parameterAsDouble(parameters, name, context)
        )
        if value is not None and not value > 0:
            raise InputError(f"{name} must be > 0, got {value:g}")
        return value

    def drone(self, parameters, context):
        """The core ``Drone``: the DRONE preset with ENDURANCE_MIN/RESERVE_MIN when given."""
        from ...core.drones import drone_preset

        alg = self.alg
        drone = drone_preset(alg.parameterAsEnumString(parameters, self.DRONE, context) or _DEFAULT_DRONE)
        changes = {}
        for name, attr in ((self.ENDURANCE_MIN, "endurance_min"), (self.RESERVE_MIN, "reserve_min")):
            value = optional_double(alg, parameters, name, context) if self._declared(name) else None
            if value is not None:
                changes[attr] = value
        if changes:
            try:
                drone = drone.with_(**changes)
            except InputError as exc:
                raise InputError(f"{self.ENDURANCE_MIN}/{self.RESERVE_MIN}: {exc}") from None
        return drone

    def settings(self, parameters, context) -> dict:
        """Everything of the flight options that needs no site, checked before it is built:
        ``drone``, ``n_drones``, ``flight`` (FlightOptions) and ``zones`` (ZoneOptions), the
        keywords of ``FlightPlanOptions``."""
        from ...core.trajectory import FlightOptions
        from ...core.zones import ZoneOptions

        alg = self.alg
        n_drones = alg.parameterAsInt(parameters, self.DRONES, context) if self._declared(self.DRONES) else 1
        if n_drones < 1:
            raise InputError(f"{self.DRONES} must be >= 1, got {n_drones}")
        flight = {}
        if self._declared(self.SHOT_TIME):
            shot = alg.parameterAsDouble(parameters, self.SHOT_TIME, context)
            if shot < 0:
                raise InputError(f"{self.SHOT_TIME} must be >= 0, got {shot:g}")
            flight["shot_time_s"] = shot
        if self._declared(self.SPEED):
            flight["speed"] = self.positive(parameters, self.SPEED, context, optional=True)
        if self._declared(self.PHOTO_INTERVAL):
            flight["photo_interval_s"] = self.positive(parameters, self.PHOTO_INTERVAL, context)
        zones = {}
        if self._declared(self.SUBZONE_AREA):
            zones["subzone_building_area"] = self.positive(parameters, self.SUBZONE_AREA, context)
        from ...core.missions.export import flight_limits

        drone = self.drone(parameters, context)
        # every flight fits one mission in every format (PX4's item limit is the strictest)
        flight.update(flight_limits(drone, "px4"))
        return {
            "drone": drone,
            "n_drones": n_drones,
            "flight": FlightOptions(**flight),
            "zones": ZoneOptions(**zones),
        }

    def source(self, parameters, name, context, feedback):
        """(shapely geometries, pyproj CRS) of an optional vector parameter; ``None`` if empty."""
        from ...core.geo import parse_crs

        alg = self.alg
        source = alg.parameterAsSource(parameters, name, context)
        if source is None:
            if parameters.get(name) not in (None, ""):
                raise QgsProcessingException(alg.invalidSourceError(parameters, name))
            return None
        geoms, wkt = qgis_io.geometries_from_source(source, feedback.isCanceled)
        return geoms, parse_crs(wkt, name)

    def zones_and_takeoffs(self, parameters, context, feedback, site, n_drones):
        """User zones and take-off points in the model's local frame (``None`` when not given)."""
        import shapely

        frame = site.model.frame
        zones = takeoffs = None
        read = self.source(parameters, self.ZONES, context, feedback) if self._declared(self.ZONES) else None
        if read is not None:
            geoms, crs = read
            zones = [frame.geometry_from_crs(crs, g) for g in geoms]
            if not zones:
                raise InputError(f"{self.ZONES}: the layer has no zone polygons")
        read = self.source(parameters, self.TAKEOFF, context, feedback) if self._declared(self.TAKEOFF) else None
        if read is not None:
            geoms, crs = read
            points = [p for g in geoms for p in shapely.get_parts(g) if not p.is_empty]
            takeoffs = [frame.from_crs(crs, [p.x], [p.y])[0, :2] for p in points]
            n_zones = len(zones) if zones is not None else n_drones
            if len(takeoffs) not in (1, n_zones):
                raise InputError(
                    f"{self.TAKEOFF}: {len(takeoffs)} points for {n_zones} zones; give one point "
                    f"for all zones or one per zone"
                )
        return zones, takeoffs

    # -----------------------------------------------------------------------------------------
    def plan_site(self, parameters, context, feedback, end: float = 1.0) -> PlannedSite:
        """Site -> optimised views -> flights (``ovp:planflights``), progress 0..``end``.

        Reads the site, view and flight parameters (all checked before the site is built) and
        writes nothing.  Raises ``Cancelled`` when the feedback is cancelled.
        """
        from ...core.pipeline import plan_site
        from ...core.plan import FlightPlanOptions
        from ...core.site import build_site

        alg = self.alg
        view_options = ViewParameters(alg).read(parameters, context)
        engine = ViewParameters(alg).engine(parameters, context)
        settings = self.settings(parameters, context)
        site_params = SiteParameters(alg)
        inputs, site_options = site_params.read(parameters, context, feedback)
        prog = qgis_io.progress_for(feedback).sub(0.0, end)
        timings = {}
        t = time.perf_counter()
        site = build_site(
            inputs, site_options, progress=prog.sub(0.0, 0.05), view_distance=view_options.resolved_distance()
        )
        timings["rough_model"] = round(time.perf_counter() - t, 3)
        site_params.report_model(site.model, feedback)
        site_params.report_obstacles(site, feedback)
        zones, takeoffs = self.zones_and_takeoffs(parameters, context, feedback, site, settings["n_drones"])
        options = FlightPlanOptions(
            **settings, user_zones=zones, takeoffs=takeoffs, seed=view_options.seed
        )
        # views, flights, the safety audit (before anything is written) and the flown views'
        # levels: the pipeline the command line runs
        result = plan_site(site, view_options, options, progress=prog.sub(0.05, 1.0),
                           log=self.audit_log(feedback), engine_options=engine)
        plan, fplan = result.views, result.flights
        timings.update({k: v for k, v in result.timings.items() if k != "plan_views"})
        self.name_obstacles(site, fplan)
        feedback.pushInfo(
            self.tr("{0} optimised views; {1} % of the evaluation points at level I.").format(
                len(plan.views), f"{float(plan.report['levels']['I']['percent']):g}"
            )
        )
        self.report_zones(fplan, feedback)
        if feedback.isCanceled():
            raise Cancelled()
        return PlannedSite(site, plan, options, fplan, timings)

    @staticmethod
    def audit_log(feedback):
        """The audit's line to the log: information, or a warning when it failed."""

        def log(line: str, ok: bool) -> None:
            (feedback.pushInfo if ok else feedback.pushWarning)(line)

        return log

    def audit(self, site, fplan, feedback, view_plan=None) -> dict:
        """The safety audit of the flights (:func:`core.pipeline.safety_audit`, as the ``ovp``
        command line runs it), its line to the log; raises ``SafetyError`` when it fails."""
        from ...core.pipeline import safety_audit

        try:
            return safety_audit(site, fplan, view_plan, self.audit_log(feedback))
        finally:
            self.name_obstacles(site, fplan)

    @staticmethod
    def name_obstacles(site, fplan) -> None:
        """The audit's obstacle summary with Processing's parameter names in its notes."""
        if fplan.report.get("safety", {}).get("obstacles") is not None:
            fplan.report["safety"]["obstacles"] = obstacles_summary(site.obstacles)

    def layers(self, site, views, fplan, drone_name: str, names, view_ids=None) -> dict:
        """The core layers of ``names`` (of :attr:`FLIGHT_SINKS`): ``{name: (Layer, wkb type)}``.

        ``view_ids`` (one per view) replaces the view indices of the waypoints' ``view_id``,
        so that they name the features of a views layer that was read in.
        """
        from ...core.plan import flights_layers, zones_layers

        out = {}
        if self.ZONES_OUT in names or self.SUBZONES in names:
            zl, sl = zones_layers(site, fplan)
            out[self.ZONES_OUT] = (zl, WKB_MULTIPOLYGON)
            out[self.SUBZONES] = (sl, WKB_MULTIPOLYGON)
        if self.FLIGHTS in names or self.WAYPOINTS in names:
            fl, wl = flights_layers(site, views, fplan, drone_name)
            if view_ids is not None:
                wl.columns["view_id"] = [
                    int(view_ids[v]) if v >= 0 else -1 for v in wl.columns["view_id"]
                ]
            out[self.FLIGHTS] = (fl, WKB_LINESTRINGZ)
            out[self.WAYPOINTS] = (wl, WKB_POINTZ)
        if self.VIEWS in names:
            out[self.VIEWS] = (views_layer(site.model, views), WKB_POINTZ)
        return {name: out[name] for name in self.FLIGHT_SINKS if name in names}

    def write(self, parameters, context, layers: dict, report: dict | None, fplan) -> dict:
        """Write ``layers`` (of :meth:`layers`) to their sinks and ``report`` to REPORT when
        asked for; the results with FLIGHT_COUNT."""
        alg = self.alg
        results = {}
        for param, (layer, geometry_type) in layers.items():
            results[param] = qgis_io.write_layer(
                alg, parameters, param, context, layer, geometry_type=geometry_type
            )
        report_path = alg.parameterAsFileOutput(parameters, self.REPORT, context)
        if report_path and report is not None:
            results[self.REPORT] = qgis_io.write_json(report_path, report, self.REPORT)
        results[self.FLIGHT_COUNT] = len(fplan.flights)
        return results

    def report_zones(self, fplan, feedback) -> None:
        """One line per zone, to the log."""
        for z in fplan.report["zones"]:
            feedback.pushInfo(
                self.tr(
                    "Zone {0}: {1} m2, {2} flights, {3} km, {4} min, {5} view and {6} interpolated "
                    "images."
                ).format(
                    z["id"], f"{z['area_m2']:.0f}", z["flights_count"],
                    f"{z['trajectory_length_m'] / 1000:.2f}", f"{z['planned_time_min']:.1f}",
                    z["view_images"], z["interpolated_images"],
                )
            )


class PlanFlightsAlgorithm(SiteParameterNames, ViewParameterNames, FlightParameterNames, OvpAlgorithm):
    """Site -> optimised views -> zones, sub-zones, flights and waypoints per drone, report.

    The site parameters are those of ``ovp:roughmodel`` (:mod:`..site_params`), the camera and
    view parameters those of ``ovp:planviews`` (:mod:`..view_params`), the zone and flight
    parameters those of :class:`FlightParameters`.
    """

    def name(self) -> str:
        return "planflights"

    def displayName(self) -> str:
        return self.tr("Plan flights per drone")

    def group(self) -> str:
        return self.tr("Flights")

    def groupId(self) -> str:
        return "flights"

    def tags(self):
        return ["ovp", "uav", "drone", "photogrammetry", "flight planning", "flights", "zones",
                "waypoints", "battery", "take-off", "views", "oblique"]

    def shortHelpString(self) -> str:
        return self.tr(
            "Plans the flights that take the optimised views of a site (OVP), per drone and per "
            "battery.\n\n"
            "Site and view inputs: the same as in Plan optimised views (the site, the safety "
            "margin and minimum height above ground, the flight area FLIGHT_AREA and "
            "EXTENT_BUFFER, the camera, GSD or DISTANCE, OVERLAP, TH and the advanced view "
            "parameters); with several drones or ZONES the site is zoned first and each zone's "
            "views, tours and flights are planned on their own (advanced: WORKERS Dask worker "
            "processes, MEMORY_BUDGET). Flights stay inside the flight "
            "area.\n\n"
            "Zones: DRONES zones balanced by flight time (each view costs its shot plus the leg "
            "to its nearest neighbour), one per drone; or your own zone polygons (ZONES), which "
            "must not overlap and must cover every view (DRONES is then not used). Each zone is "
            "split into sub-zones of at most SUBZONE_AREA m2 of building footprint.\n\n"
            "Flights: in each sub-zone the views are grouped into consistent sweeps and ordered "
            "in tours from the take-off point; the tour is cut into flights that fit one "
            "battery (ENDURANCE_MIN less RESERVE_MIN, empty: the drone preset's), at SPEED "
            "(empty: the preset's cruise speed), with SHOT_TIME s of hover per view. Every "
            "flight takes off vertically, climbs, transits to its first view, returns above the "
            "take-off point and lands; a leg that would enter the safe-flying zone becomes an "
            "up-and-over detour. Photos are also taken every PHOTO_INTERVAL s on survey legs."
            " Each flight also fits one mission in every format: every autopilot item (take-off, "
            "gimbal, camera, delays, landing, long-leg splits) is counted against PX4's 500 items, "
            "and the drone's waypoint limit holds; consecutive waypoints stay at least 0.6 m apart "
            "(DJI refuses less than 0.5 m) and are never the same point. Drones are kept apart: each zone's flights stay the "
            "safety margin inside its borders with other zones (views near a border move inward "
            "by up to 1.5 x the margin), so the paths of two drones are at least 2 x the margin "
            "apart."
            "\n\n"
            "Take-off: TAKEOFF is a point layer with one point for all zones or one per zone (in "
            "zone order); a point must lie on the site, on open ground outside the safe-flying "
            "zone. Empty: one is chosen per zone.\n\n"
            "Safety audit: before anything is written, every flight is sampled every 0.5 m and "
            "measured against the obstacles (the boxes, every DSM cell above the ground, the "
            "mesh); a sample closer than the margin, below the minimum height above ground or "
            "outside the flight area stops the run with an error. The log gives the audit in "
            "one line, the report its figures (safety).\n\n"
            "Drones: P4RTK (Phantom 4 RTK), M300 (Matrice 300 RTK), M350 (Matrice 350 RTK), M3E "
            "(Mavic 3 Enterprise), QUAD (a PX4/ArduPilot quadcopter).\n\n"
            "Outputs, in the site's projected metre CRS: Zones (zone, area_m2, drone, subzones, "
            "flights) and Sub-zones (zone, subzone, label, area_m2, building_area_m2), "
            "polygons; Flights, LineStringZ with absolute heights (zone, subzone, flight, drone, "
            "length_m, time_min, views); Waypoints, PointZ (zone, flight, sequence, action: "
            "takeoff, climb, transit, detour, photo, return or land, heading_deg, pitch_deg, "
            "view_id, z_m); the optimised views, PointZ as in Plan optimised views; an optional "
            "JSON report (the view report plus zones[] with take-off point, length, time, "
            "images and flights per zone, safety: the audit, and site: the obstacle model). "
            "FLIGHT_COUNT is the number of flights.\n\n"
            "Run time: the view planning takes most of it (about 30 s for the sample campus)."
        )

    # -----------------------------------------------------------------------------------------
    def initAlgorithm(self, config=None):
        SiteParameters(self).declare()
        ViewParameters(self).declare()
        flight = FlightParameters(self)
        flight.declare()
        flight.declare_sinks(self.FLIGHT_SINKS)
        flight.declare_report()

    # -----------------------------------------------------------------------------------------
    def processAlgorithm(self, parameters, context, feedback):
        return self.guarded(parameters, context, feedback, self.tr("Cancelled: no outputs were written."))

    def _run(self, parameters, context, feedback):
        flight = FlightParameters(self)
        planned = flight.plan_site(parameters, context, feedback)
        feedback.setProgress(100)
        # Nothing is written before this point, so a cancelled run leaves no outputs.
        layers = flight.layers(
            planned.site, planned.view_plan.views, planned.fplan, planned.options.drone.name,
            self.FLIGHT_SINKS,
        )
        return flight.write(parameters, context, layers, planned.report(), planned.fplan)
