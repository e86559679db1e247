"""The site parameters shared by every algorithm that builds a site (``ovp:roughmodel``,
``ovp:planviews``, ...): one declaration and one reader, so the algorithms cannot drift.

The parameters (``INPUT`` ... ``EXTENT_BUFFER``) become a core
:class:`~ovp_planner.core.site.SiteInputs` (footprints, DSM, DTM, a mesh or a CityJSON file,
and the allowed flight area, read through QGIS/GDAL by :mod:`.qgis_io`) and
:class:`~ovp_planner.core.config.SiteOptions` (heights, tiers, safe-zone margin, minimum
height above ground and the extent buffer of a footprints-only site).
"""

from __future__ import annotations

from qgis.core import (
    QgsProcessingAlgorithm,
    QgsProcessingException,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterCrs,
    QgsProcessingParameterEnum,
    QgsProcessingParameterFeatureSource,
    QgsProcessingParameterField,
    QgsProcessingParameterFile,
    QgsProcessingParameterNumber,
    QgsProcessingParameterRasterLayer,
    QgsProcessingParameterString,
)
from qgis.PyQt.QtCore import QCoreApplication

from ..core.errors import InputError
from . import qgis_io
from .compat import FILE_BEHAVIOR_FILE, NUMBER_DOUBLE, SOURCE_VECTOR_POLYGON, set_advanced

__all__ = [
    "SiteParameterNames", "SiteParameters", "MESH_EXTENSIONS", "CITYJSON_KINDS", "site_report",
    "obstacles_summary",
]

#: mesh formats the core reads (trimesh)
MESH_EXTENSIONS = (".obj", ".ply", ".glb", ".gltf", ".stl")
#: the CITYJSON_AS choices (the core's ``--cityjson-as``), the default first
CITYJSON_KINDS = ("mesh", "boxes")


def obstacles_summary(obstacles) -> dict | None:
    """``Obstacles.summary()`` with the Processing parameter names in its notes (the core's
    name the command line's flags)."""
    if obstacles is None:
        return None
    summary = obstacles.summary()
    summary["notes"] = [qgis_io.parameter_names(n) for n in summary.get("notes", [])]
    return summary


def site_report(site) -> dict:
    """The site's part of a JSON report: ``{"obstacles": ...}``, the obstacle model's summary
    (as ``report["site"]["obstacles"]`` of the ``ovp`` command line)."""
    return {"obstacles": obstacles_summary(getattr(site, "obstacles", None))}


class SiteParameterNames:
    """The site parameter names as class constants (a mixin for the algorithms)."""

    INPUT = "INPUT"
    HEIGHT_FIELD = "HEIGHT_FIELD"
    DEFAULT_HEIGHT = "DEFAULT_HEIGHT"
    STOREY_HEIGHT = "STOREY_HEIGHT"
    DSM = "DSM"
    DTM = "DTM"
    TIERS = "TIERS"
    MESH = "MESH"
    MESH_CRS = "MESH_CRS"
    MESH_ORIGIN = "MESH_ORIGIN"
    MESH_METADATA = "MESH_METADATA"
    CITYJSON = "CITYJSON"
    CITYJSON_CRS = "CITYJSON_CRS"
    LOD = "LOD"
    CITYJSON_AS = "CITYJSON_AS"
    MARGIN = "MARGIN"
    MIN_AGL = "MIN_AGL"
    FLIGHT_AREA = "FLIGHT_AREA"
    EXTENT_BUFFER = "EXTENT_BUFFER"

    #: every site parameter, in dialog order
    SITE_PARAMETERS = (
        INPUT, HEIGHT_FIELD, DEFAULT_HEIGHT, STOREY_HEIGHT, DSM, DTM, TIERS, MESH, MESH_CRS,
        MESH_ORIGIN, MESH_METADATA, CITYJSON, CITYJSON_CRS, LOD, CITYJSON_AS, MARGIN, MIN_AGL,
        FLIGHT_AREA, EXTENT_BUFFER,
    )
    #: those collapsed under "Advanced parameters"
    SITE_ADVANCED = (
        TIERS, STOREY_HEIGHT, MESH_CRS, MESH_ORIGIN, MESH_METADATA, CITYJSON_CRS, LOD, EXTENT_BUFFER,
    )


class SiteParameters(SiteParameterNames):
    """Declares the site parameters on an algorithm and reads them back.

    ``SiteParameters(alg).declare()`` in ``initAlgorithm``; ``SiteParameters(alg).read(...)``
    in ``processAlgorithm``, and ``report_model(...)`` for the per-feature report of the built
    model.  Its strings are translated in the context ``SiteParameters``, shared by every
    algorithm.
    """

    def __init__(self, alg: QgsProcessingAlgorithm) -> None:
        self.alg = alg

    # The context is the class name, which is where pylupdate5 files ``self.tr()`` strings.
    def tr(self, string: str) -> str:
        return QCoreApplication.translate("SiteParameters", string)

    # -----------------------------------------------------------------------------------------
    def declare(self) -> None:
        """Add the site parameters to the algorithm (advanced ones flagged)."""
        alg = self.alg
        alg.addParameter(
            QgsProcessingParameterFeatureSource(
                self.INPUT, self.tr("Building footprints"), [SOURCE_VECTOR_POLYGON], optional=True
            )
        )
        alg.addParameter(
            QgsProcessingParameterField(
                self.HEIGHT_FIELD,
                self.tr("Height field (empty: detect)"),
                parentLayerParameterName=self.INPUT,
                optional=True,
            )
        )
        alg.addParameter(
            QgsProcessingParameterNumber(
                self.DEFAULT_HEIGHT,
                self.tr("Default height for footprints without one (m; empty: skip them)"),
                type=NUMBER_DOUBLE,
                optional=True,
                minValue=0.0,
            )
        )
        alg.addParameter(
            QgsProcessingParameterNumber(
                self.STOREY_HEIGHT,
                self.tr("Storey height for storey fields (m)"),
                type=NUMBER_DOUBLE,
                defaultValue=3.0,
                minValue=0.1,
            )
        )
        alg.addParameter(
            QgsProcessingParameterRasterLayer(
                self.DSM, self.tr("Digital surface model (DSM)"), optional=True
            )
        )
        alg.addParameter(
            QgsProcessingParameterRasterLayer(
                self.DTM, self.tr("Digital terrain model (DTM)"), optional=True
            )
        )
        alg.addParameter(
            QgsProcessingParameterBoolean(
                self.TIERS, self.tr("Tiers: split multi-level roofs (needs a DSM)"), defaultValue=False
            )
        )
        alg.addParameter(
            QgsProcessingParameterFile(
                self.MESH,
                self.tr("Mesh (OBJ, PLY, GLB, glTF, STL)"),
                behavior=FILE_BEHAVIOR_FILE,
                optional=True,
                fileFilter=self.tr("Meshes (*.obj *.ply *.glb *.gltf *.stl)"),
            )
        )
        alg.addParameter(
            QgsProcessingParameterCrs(self.MESH_CRS, self.tr("Mesh CRS"), optional=True)
        )
        alg.addParameter(
            QgsProcessingParameterString(
                self.MESH_ORIGIN, self.tr("Mesh origin X,Y,Z (in the mesh CRS)"), optional=True
            )
        )
        alg.addParameter(
            QgsProcessingParameterFile(
                self.MESH_METADATA,
                self.tr("Mesh metadata.xml (ContextCapture SRS and origin)"),
                behavior=FILE_BEHAVIOR_FILE,
                optional=True,
                fileFilter=self.tr("Metadata (*.xml)"),
            )
        )
        alg.addParameter(
            QgsProcessingParameterFile(
                self.CITYJSON,
                self.tr("CityJSON file (buildings; 1.0, 1.1, 2.0)"),
                behavior=FILE_BEHAVIOR_FILE,
                optional=True,
                fileFilter=self.tr("CityJSON (*.json)"),
            )
        )
        alg.parameterDefinition(self.CITYJSON).setHelp(
            self.tr(
                "A 3D city model: its Building objects (with their BuildingParts) are the rough "
                "model, by their LoD1 or LoD2 surfaces; not with footprints or a mesh. The ground "
                "is the lowest vertex of each building, or the DTM."
            )
        )
        alg.addParameter(
            QgsProcessingParameterCrs(
                self.CITYJSON_CRS,
                self.tr("CityJSON CRS (when the file has no referenceSystem)"),
                optional=True,
            )
        )
        alg.addParameter(
            QgsProcessingParameterNumber(
                self.LOD,
                self.tr("CityJSON: highest LoD to use (e.g. 1.2 or 2.2; empty: the highest)"),
                type=NUMBER_DOUBLE,
                optional=True,
                minValue=0.0,
            )
        )
        alg.addParameter(
            QgsProcessingParameterEnum(
                self.CITYJSON_AS,
                self.tr("CityJSON model: mesh (the surfaces) or boxes (one per building part)"),
                options=list(CITYJSON_KINDS),
                defaultValue=CITYJSON_KINDS[0],
                usesStaticStrings=True,
            )
        )
        alg.addParameter(
            QgsProcessingParameterNumber(
                self.MARGIN,
                self.tr("Safety margin around the model (m)"),
                type=NUMBER_DOUBLE,
                defaultValue=5.0,
                minValue=0.0,
            )
        )
        alg.addParameter(
            QgsProcessingParameterNumber(
                self.MIN_AGL,
                self.tr("Minimum flying height above ground (m)"),
                type=NUMBER_DOUBLE,
                defaultValue=10.0,
                minValue=0.0,
            )
        )
        alg.addParameter(
            QgsProcessingParameterFeatureSource(
                self.FLIGHT_AREA,
                self.tr("Allowed flight area (optional)"),
                [SOURCE_VECTOR_POLYGON],
                optional=True,
            )
        )
        alg.parameterDefinition(self.FLIGHT_AREA).setHelp(
            self.tr(
                "Polygons that flights stay inside, instead of the area the data covers less the "
                "safety margin. Where the flight area reaches beyond the data, flights keep the "
                "minimum height above ground above the highest known obstacle within 50 m."
            )
        )
        alg.addParameter(
            QgsProcessingParameterNumber(
                self.EXTENT_BUFFER,
                self.tr(
                    "Without a DSM or mesh, flights stay within this distance of the footprints "
                    "(m; empty: the viewing distance + margin + 1 m)"
                ),
                type=NUMBER_DOUBLE,
                optional=True,
                minValue=0.0,
            )
        )
        for name in self.SITE_ADVANCED:
            set_advanced(alg.parameterDefinition(name))

    # -----------------------------------------------------------------------------------------
    def read(self, parameters, context, feedback):
        """The core ``(SiteInputs, SiteOptions)`` of the parameter values.

        Layers are read through QGIS/GDAL (:mod:`.qgis_io`); a value QGIS cannot resolve is an
        "invalid source/raster" error naming the parameter.  Raises ``QgsProcessingException``
        or the core's :class:`~ovp_planner.core.errors.InputError`.
        """
        from ..core.config import SiteOptions
        from ..core.site import SiteInputs

        alg = self.alg
        inputs = SiteInputs()
        source = alg.parameterAsSource(parameters, self.INPUT, context)
        if source is None and parameters.get(self.INPUT) not in (None, ""):
            raise QgsProcessingException(alg.invalidSourceError(parameters, self.INPUT))
        if source is not None:
            inputs.footprints = qgis_io.footprints_from_source(
                source, source.sourceName() or self.INPUT, feedback.isCanceled
            )
        for param, attr in ((self.DSM, "dsm"), (self.DTM, "dtm")):
            layer = alg.parameterAsRasterLayer(parameters, param, context)
            if layer is None and parameters.get(param) not in (None, ""):
                raise QgsProcessingException(alg.invalidRasterError(parameters, param))
            if layer is not None:
                setattr(inputs, attr, qgis_io.raster_from_layer(layer, layer.name() or param))

        mesh = alg.parameterAsFile(parameters, self.MESH, context)
        if mesh:
            if not mesh.lower().endswith(MESH_EXTENSIONS):
                raise InputError(
                    f"MESH {mesh!r}: unsupported format; give one of "
                    f"{', '.join(e[1:].upper() for e in MESH_EXTENSIONS)}"
                )
            inputs.mesh = mesh
            crs = alg.parameterAsCrs(parameters, self.MESH_CRS, context)
            inputs.mesh_crs = qgis_io.crs_wkt(crs) or None
            inputs.mesh_origin = qgis_io.parse_xyz(
                alg.parameterAsString(parameters, self.MESH_ORIGIN, context), "MESH_ORIGIN"
            )
            inputs.mesh_metadata = alg.parameterAsFile(parameters, self.MESH_METADATA, context) or None

        if alg.parameterDefinition(self.CITYJSON) is not None:
            self._read_cityjson(inputs, parameters, context)

        if alg.parameterDefinition(self.FLIGHT_AREA) is not None:
            area = alg.parameterAsSource(parameters, self.FLIGHT_AREA, context)
            if area is None and parameters.get(self.FLIGHT_AREA) not in (None, ""):
                raise QgsProcessingException(alg.invalidSourceError(parameters, self.FLIGHT_AREA))
            if area is not None:
                if area.featureCount() == 0:
                    raise InputError(f"{self.FLIGHT_AREA}: the layer has no features; give a polygon layer")
                inputs.flight_area = qgis_io.footprints_from_source(
                    area, area.sourceName() or self.FLIGHT_AREA, feedback.isCanceled
                )

        height_field = (alg.parameterAsString(parameters, self.HEIGHT_FIELD, context) or "").strip()
        default_height = self._optional_double(parameters, self.DEFAULT_HEIGHT, context)
        extent_buffer = None
        if alg.parameterDefinition(self.EXTENT_BUFFER) is not None:
            extent_buffer = self._optional_double(parameters, self.EXTENT_BUFFER, context)
            if extent_buffer is not None and not extent_buffer >= 0:
                raise InputError(f"{self.EXTENT_BUFFER} must be >= 0 m, got {extent_buffer:g}")
        options = SiteOptions(
            height_field=height_field or None,
            default_height=default_height,
            storey_height=alg.parameterAsDouble(parameters, self.STOREY_HEIGHT, context),
            tiers=alg.parameterAsBoolean(parameters, self.TIERS, context),
            margin=alg.parameterAsDouble(parameters, self.MARGIN, context),
            min_agl=alg.parameterAsDouble(parameters, self.MIN_AGL, context),
            extent_buffer=extent_buffer,
        )
        return inputs, options

    def _read_cityjson(self, inputs, parameters, context) -> None:
        """CITYJSON and its CRS, LoD and model kind into ``inputs`` (the core checks them)."""
        alg = self.alg
        path = alg.parameterAsFile(parameters, self.CITYJSON, context)
        given = [n for n in (self.CITYJSON_CRS, self.LOD) if parameters.get(n) not in (None, "")]
        if not path:
            if given:
                raise InputError(f"{given[0]} needs CITYJSON (a CityJSON file)")
            return
        inputs.cityjson = path
        crs = alg.parameterAsCrs(parameters, self.CITYJSON_CRS, context)
        # By its EPSG code where it has one: QGIS 3.22's WKT of a compound CRS (7415 = RD New
        # + NAP) keeps the horizontal part only, and the vertical datum would be lost.
        auth = crs.authid() if crs is not None and crs.isValid() else ""
        inputs.cityjson_crs = auth if auth.upper().startswith("EPSG:") else (qgis_io.crs_wkt(crs) or None)
        inputs.lod = self._optional_double(parameters, self.LOD, context)
        kind = alg.parameterAsEnumString(parameters, self.CITYJSON_AS, context) or CITYJSON_KINDS[0]
        if kind not in CITYJSON_KINDS:
            raise InputError(f"{self.CITYJSON_AS} must be {' or '.join(CITYJSON_KINDS)}, got {kind!r}")
        inputs.cityjson_as = kind

    def _optional_double(self, parameters, name, context) -> float | None:
        """An optional number parameter (a number or, from qgis_process, a string): ``None``
        when it is empty."""
        alg = self.alg
        if not (alg.parameterAsString(parameters, name, context) or "").strip():
            return None
        return alg.parameterAsDouble(parameters, name, context)

    # -----------------------------------------------------------------------------------------
    def site_for_views(self, inputs, options, read_views, progress):
        """The site of algorithms that are given views instead of a camera (``ovp:zones``,
        ``ovp:trajectories``), and the views: ``(site, *read_views(site.model.frame))``.

        The data extent of a site without a DSM or mesh is the footprints buffered by the
        viewing distance + margin + 1 m (unless EXTENT_BUFFER is given); with no camera, the
        viewing distance is that of the default camera and GSD, or, when a view lies farther
        from the footprints (in plan), that view's distance, so that every view lies inside.
        """
        from ..core.site import build_site

        site = build_site(inputs, options, progress=progress.sub(0.0, 0.5))
        read = read_views(site.model.frame)
        distance = self._views_distance(site, options, read[0])
        if distance is not None:
            site = build_site(inputs, options, progress=progress.sub(0.5, 1.0), view_distance=distance)
        progress(1.0)
        return (site, *read)

    @staticmethod
    def _views_distance(site, options, views) -> float | None:
        """The farthest plan distance of ``views`` from the buildings when it exceeds the default
        viewing distance and sets the site's extent (footprints only, no EXTENT_BUFFER); else None."""
        import shapely

        from ..core.camera import camera_preset
        from ..core.planviews import ViewPlanOptions

        obstacles = getattr(site, "obstacles", None)
        buildings = [b.footprint for b in site.model.buildings]
        if obstacles is None or obstacles.source or options.extent_buffer is not None or not buildings:
            return None
        if not len(views.position):
            return None
        union = shapely.union_all(buildings)
        reach = float(shapely.distance(union, shapely.points(views.position[:, :2])).max())
        default = ViewPlanOptions(camera=camera_preset("P1")).resolved_distance()
        return reach if reach > default else None

    def report_obstacles(self, site, feedback) -> None:
        """The obstacle model's notes (what is unknown, where flights may go), as warnings."""
        obstacles = getattr(site, "obstacles", None)
        for note in obstacles.notes if obstacles is not None else ():
            feedback.pushWarning(qgis_io.parameter_names(qgis_io.one_line(note)))

    def report_model(self, model, feedback) -> None:
        """The per-feature report: problems as warnings, notes and tiering as information."""
        report = model.report
        rules = list(report.issues)
        for k, line in enumerate(report.lines()):
            rule = rules[k] if k < len(rules) else ""
            if rule == "tiered" or not rule:
                feedback.pushInfo(line)
            else:
                feedback.pushWarning(line)
        s = model.summary()
        h = s["height_m"]
        if h["max"] is not None:
            feedback.pushInfo(
                self.tr("{0} model with {1} buildings, heights {2}-{3} m (median {4} m).").format(
                    s["kind"], s["buildings"], f"{h['min']:.1f}", f"{h['max']:.1f}", f"{h['median']:.1f}"
                )
            )
        else:
            feedback.pushInfo(self.tr("{0} model without buildings.").format(s["kind"]))
