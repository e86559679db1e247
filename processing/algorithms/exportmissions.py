"""``ovp:exportmissions``: a Waypoints layer -> mission files per zone and flight (KML, DJI
WPML, QGroundControl .plan, QGC WPL 110), through ``core.missions.export``."""

from __future__ import annotations

from qgis.core import (
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingOutputNumber,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterFile,
    QgsProcessingParameterFolderDestination,
)
from qgis.PyQt.QtCore import QCoreApplication

from ...core.camera import CAMERAS
from ...core.errors import Cancelled
from .. import qgis_io
from ..compat import FILE_BEHAVIOR_FILE, SOURCE_VECTOR_POINT, set_advanced
from ..view_params import DEFAULT_CAMERA, add_choice
from .base import OvpAlgorithm
from .planflights import FlightParameterNames, FlightParameters

__all__ = [
    "ExportMissionsAlgorithm",
    "MissionParameterNames",
    "MissionParameters",
    "FORMAT_CHOICES",
    "FIRMWARE_CHOICES",
    "HEIGHT_REF_CHOICES",
    "VERTICAL_DATUM_CHOICES",
]

#: FORMATS values, the core's format names (``core.missions.export.MISSION_FORMATS``; static
#: strings: ``FORMATS=plan`` in qgis_process, repeated or comma-separated for several)
FORMAT_CHOICES = ["kml", "wpml", "plan", "wpl"]
FIRMWARE_CHOICES = ["px4", "ardupilot"]
HEIGHT_REF_CHOICES = ["relative", "egm96", "wgs84"]
#: ``unknown``: the waypoints layer's CRS tells, when it has a vertical part
VERTICAL_DATUM_CHOICES = ["unknown", "egm96", "wgs84"]


class MissionParameterNames:
    """The mission export parameter and output names as class constants (a mixin)."""

    FORMATS = "FORMATS"
    FIRMWARE = "FIRMWARE"
    CAMERA = "CAMERA"
    HEIGHT_REF = "HEIGHT_REF"
    VERTICAL_DATUM = "VERTICAL_DATUM"
    GEOID = "GEOID"
    MISSIONS = "MISSIONS"
    FILE_COUNT = "FILE_COUNT"


class MissionParameters(MissionParameterNames):
    """Declares the mission export parameters and outputs on an algorithm, reads them back and
    writes the missions (``ovp:exportmissions``, ``ovp:fullpipeline``).

    Its strings are translated in the context ``MissionParameters``, shared by both.
    """

    def __init__(self, alg: QgsProcessingAlgorithm) -> None:
        self.alg = alg

    # The context is the class name, which is where pylupdate5 files ``self.tr()`` strings.
    def tr(self, string: str) -> str:
        return QCoreApplication.translate("MissionParameters", string)

    # -----------------------------------------------------------------------------------------
    def declare(self, camera: bool = True) -> None:
        """Add FORMATS, FIRMWARE, (CAMERA), HEIGHT_REF, VERTICAL_DATUM, GEOID, the MISSIONS
        folder and FILE_COUNT.  ``camera=False`` when the algorithm has the view planning's
        CAMERA already."""
        alg = self.alg
        alg.addParameter(
            QgsProcessingParameterEnum(
                self.FORMATS,
                self.tr("Mission formats (empty: every one the drone can fly)"),
                options=FORMAT_CHOICES,
                allowMultiple=True,
                defaultValue=None,
                optional=True,
                usesStaticStrings=True,
            )
        )
        add_choice(alg, self.FIRMWARE, self.tr("Autopilot of the .plan and .waypoints files"), FIRMWARE_CHOICES, "px4")
        if camera:
            add_choice(alg, self.CAMERA, self.tr("Camera (the DJI WPML payload)"), list(CAMERAS), DEFAULT_CAMERA)
        add_choice(alg, self.HEIGHT_REF, self.tr("Heights in the mission files"), HEIGHT_REF_CHOICES, "relative")
        add_choice(alg, self.VERTICAL_DATUM, self.tr("Vertical datum of the site's heights"), VERTICAL_DATUM_CHOICES,
                   "unknown")
        alg.addParameter(
            QgsProcessingParameterFile(
                self.GEOID,
                self.tr("EGM96 geoid grid (.gtx or GeoTIFF; empty: the system's)"),
                behavior=FILE_BEHAVIOR_FILE,
                optional=True,
                fileFilter=self.tr("Geoid grids (*.gtx *.tif *.tiff)"),
            )
        )
        for name in (self.VERTICAL_DATUM, self.GEOID):
            set_advanced(alg.parameterDefinition(name))
        alg.addParameter(
            QgsProcessingParameterFolderDestination(self.MISSIONS, self.tr("Mission folder"))
        )
        alg.addOutput(QgsProcessingOutputNumber(self.FILE_COUNT, self.tr("Number of mission files")))

    # -----------------------------------------------------------------------------------------
    def read(self, parameters, context, drone_key: str, crs=None) -> dict:
        """The export settings: ``formats``, ``firmware``, ``camera``, ``height_ref``,
        ``vertical_datum`` (``unknown``: the one ``crs``, a pyproj CRS, tells, else None),
        ``geoid`` (a core ``Geoid`` or None) and ``folder``, checked before anything is planned.
        """
        from ...core.missions.export import export_settings, vertical_datum_of

        alg = self.alg
        camera = alg.parameterAsEnumString(parameters, self.CAMERA, context) or DEFAULT_CAMERA
        # An empty optional choice reads as [""] on QGIS 3.22.
        chosen = [f for f in alg.parameterAsEnumStrings(parameters, self.FORMATS, context) if f]
        datum = alg.parameterAsEnumString(parameters, self.VERTICAL_DATUM, context) or "unknown"
        settings = export_settings(
            drone_key, camera, chosen,
            alg.parameterAsEnumString(parameters, self.FIRMWARE, context) or "px4",
            alg.parameterAsEnumString(parameters, self.HEIGHT_REF, context) or "relative",
            vertical_datum_of(crs) if datum == "unknown" else datum,
            (alg.parameterAsFile(parameters, self.GEOID, context) or "").strip() or None,
        )
        folder = alg.parameterAsFileOutput(parameters, self.MISSIONS, context)
        if not folder:
            raise QgsProcessingException(alg.invalidSinkError(parameters, self.MISSIONS))
        return {**vars(settings), "folder": folder}

    def missions(self, columns: dict, export: dict, drone, speed: float, shot_time_s: float) -> list:
        """Core ``Mission`` objects of waypoint ``columns`` (:func:`..qgis_io.waypoints_from_source`):
        the layer's flights, decoded, through the mission builder of ``ovp plan``."""
        from ...core.missions.export import missions_from_waypoints

        return missions_from_waypoints(
            columns["x"], columns["y"], columns["z"], columns["crs"], columns["zone"], columns["flight"],
            columns["sequence"], columns["action"], columns["heading_deg"], columns["pitch_deg"],
            speed=speed, shot_time_s=shot_time_s, drone_name=drone.name,
            height_ref=export["height_ref"], vertical_datum=export["vertical_datum"],
            geoid=export["geoid"],
        )

    def plan_missions(self, planned, export: dict) -> list:
        """Core ``Mission`` objects of the flights of ``planned`` (a ``PlannedSite``), built as
        ``ovp plan`` builds them (:func:`core.missions.export.missions_from_plan`)."""
        from ...core.missions.export import missions_from_plan

        options = planned.options
        return missions_from_plan(
            planned.site, planned.fplan, planned.view_plan.views,
            options.flight.speed or options.drone.cruise_speed, options.flight.shot_time_s,
            options.drone.name, export["height_ref"], export["vertical_datum"], export["geoid"],
        )

    def write(self, missions: list, export: dict, drone_key: str, feedback) -> dict:
        """Write the mission files; the results ``MISSIONS`` (folder) and ``FILE_COUNT``."""
        from ...core.missions.export import write_missions

        files = write_missions(
            missions, export["folder"], export["formats"], firmware=export["firmware"],
            drone=drone_key, camera=export["camera"],
        )
        feedback.pushInfo(
            self.tr("{0} mission files ({1}) for {2} flights in {3}.").format(
                len(files), ", ".join(export["formats"]), len(missions), export["folder"]
            )
        )
        return {self.MISSIONS: export["folder"], self.FILE_COUNT: len(files)}


class ExportMissionsAlgorithm(FlightParameterNames, MissionParameterNames, OvpAlgorithm):
    """Waypoints layer -> mission files, one folder per zone (drone), one file per flight."""

    #: the flight parameters this algorithm reads (as in ``ovp:planflights``)
    INPUTS = (FlightParameterNames.DRONE, FlightParameterNames.SPEED, FlightParameterNames.SHOT_TIME)

    def name(self) -> str:
        return "exportmissions"

    def displayName(self) -> str:
        return self.tr("Export missions")

    def group(self) -> str:
        return self.tr("Missions")

    def groupId(self) -> str:
        return "missions"

    def tags(self):
        return ["ovp", "uav", "drone", "mission", "export", "kml", "kmz", "wpml", "dji", "qgroundcontrol",
                "plan", "waypoints", "px4", "ardupilot", "egm96"]

    def shortHelpString(self) -> str:
        return self.tr(
            "Writes the mission files of planned flights: one folder per zone (one drone), one "
            "file per flight and format, for the drone's app or ground station.\n\n"
            "WAYPOINTS: the Waypoints layer of Plan trajectories for views or Plan flights per "
            "drone (PointZ with absolute heights, or a z_m field; zone, flight, sequence, action, "
            "heading_deg and pitch_deg), in any CRS. Each flight's first waypoint is its take-off "
            "point on the ground.\n\n"
            "FORMATS, any of: kml (Google Earth, zone_<k>/flight_<j>.kml, plus zone_<k>/"
            "zone_<k>.kml and site.kml), wpml (DJI WPML, flight_<j>.kmz for DJI Pilot 2; needs a "
            "DJI drone and a camera it carries), plan (QGroundControl .plan) and wpl (QGC WPL "
            "110 .waypoints, for Mission Planner). Empty: every format the DRONE and CAMERA can "
            "fly. FIRMWARE, px4 or ardupilot, sets the commands of the .plan and .waypoints "
            "files. Every mission is checked before the first file is written; files of the same "
            "name in MISSIONS are replaced.\n\n"
            "DRONE (P4RTK, M300, M350, M3E, QUAD) and CAMERA (P1, FC6310R, PSDK102S, "
            "IXM-RS150F, M3E) name the DJI WPML drone and payload. SPEED is the cruise speed "
            "(m/s; empty: the drone preset's); each view hovers SHOT_TIME s for its photo.\n\n"
            "Heights: HEIGHT_REF relative writes heights above the take-off point; egm96 "
            "(orthometric) and wgs84 (ellipsoidal, for kml and wpml only: .plan and .waypoints "
            "take egm96 or relative) write absolute heights, which need the "
            "VERTICAL_DATUM of the site's heights (unknown: what the layer's CRS says, usually "
            "nothing) and an EGM96 geoid grid (GEOID, empty: the system's egm96_15.gtx of "
            "proj-data). Without them the export stops rather than write wrong heights.\n\n"
            "Outputs: MISSIONS, the folder, and FILE_COUNT, the number of files written."
        )

    # -----------------------------------------------------------------------------------------
    def initAlgorithm(self, config=None):
        self.addParameter(
            QgsProcessingParameterFeatureSource(
                self.WAYPOINTS, self.tr("Waypoints (from Plan trajectories or Plan flights)"),
                [SOURCE_VECTOR_POINT],
            )
        )
        FlightParameters(self).declare(self.INPUTS)
        MissionParameters(self).declare()

    # -----------------------------------------------------------------------------------------
    def processAlgorithm(self, parameters, context, feedback):
        return self.guarded(parameters, context, feedback, self.tr("Cancelled: no files were written."))

    def _run(self, parameters, context, feedback):
        flight = FlightParameters(self)
        settings = flight.settings(parameters, context)
        drone = settings["drone"]
        drone_key = self.parameterAsEnumString(parameters, self.DRONE, context) or "M300"
        source = self.parameterAsSource(parameters, self.WAYPOINTS, context)
        if source is None:
            raise QgsProcessingException(self.invalidSourceError(parameters, self.WAYPOINTS))
        columns = qgis_io.waypoints_from_source(source, self.WAYPOINTS, feedback.isCanceled)
        mission = MissionParameters(self)
        export = mission.read(parameters, context, drone_key, columns["crs"])
        feedback.setProgress(30)
        missions = mission.missions(
            columns, export, drone, settings["flight"].speed or drone.cruise_speed,
            settings["flight"].shot_time_s,
        )
        if feedback.isCanceled():
            raise Cancelled()
        feedback.setProgress(60)
        results = mission.write(missions, export, drone_key, feedback)
        feedback.setProgress(100)
        return results
