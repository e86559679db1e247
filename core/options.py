"""Every user-facing option, declared once: name, kind, unit, default, range, help, group.

Both front-ends are generated from these declarations: the ``ovp`` command line's flags and
their ``--help`` (:func:`add_arguments`, CLI flag :func:`~.errors.option_flag` of the name) and
the Processing parameters with their translated help (``processing/options.py``; parameter
name :attr:`Option.parameter`).  Values from either front-end go through one check
(:func:`coerce`, :func:`check_rules`), whose :class:`~.errors.InputError` names options as
``{name}`` placeholders that each front-end renders as its own flag or parameter.

No QGIS here: the help strings are marked for Qt's translation tools with the no-op
:func:`QT_TRANSLATE_NOOP` (context ``OvpOptions``), which pylupdate5 finds in ``.py`` files;
Processing translates them with ``QCoreApplication.translate("OvpOptions", text)``.
"""

from __future__ import annotations

import math
import re
from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field

from .camera import CAMERAS
from .drones import DRONES
from .errors import InputError, option_flag

__all__ = [
    "Option", "OPTIONS", "GROUPS", "GROUP_TITLES", "COMMAND_GROUPS", "ALGORITHM_GROUPS", "CLI_ONLY",
    "PROCESSING_ONLY", "INTERNAL_FIELDS", "QT_TRANSLATE_NOOP", "TR_CONTEXT", "coerce", "check_rules",
    "check_takeoff_count", "group", "option", "render", "cli_help", "add_arguments", "parameter_name",
]

#: the translation context of every option label and help text
TR_CONTEXT = "OvpOptions"


def QT_TRANSLATE_NOOP(context: str, text: str) -> str:  # noqa: N802 (the name pylupdate5 looks for)
    """Mark ``text`` for translation in ``context``; returns it unchanged (Processing translates)."""
    return text


#: the words Processing's parameter help adds to an option's sentence
UNIT_TEXT = QT_TRANSLATE_NOOP("OvpOptions", "Unit: {0}.")
DEFAULT_TEXT = QT_TRANSLATE_NOOP("OvpOptions", "Default: {0}.")
OPTIONAL_TEXT = QT_TRANSLATE_NOOP("OvpOptions", "Optional.")
#: the camera's default (:func:`.drones.default_camera`): a drone with an integrated camera
#: (M3E, M4E, P4RTK, ...) flies it, one with a payload mount (M300, M350, M400) the P1
DRONE_CAMERA_TEXT = QT_TRANSLATE_NOOP("OvpOptions", "the drone's own camera, else P1")



@dataclass(frozen=True)
class Option:
    """One option of the pipeline.

    ``name`` is the Python keyword and the ``{name}`` of messages; the CLI flag is
    ``--name-with-dashes`` and the Processing parameter ``parameter`` (default ``NAME``).
    ``kind``: ``float``, ``int``, ``bool`` (a flag), ``choice``, ``text``, ``floats`` (``sizes``
    numbers, comma-separated), ``vector``, ``raster``, ``file``, ``files``, ``folder``, ``folders``, ``crs``,
    ``field``.  ``label`` is the short Processing description, ``help`` one sentence (no flag
    names; ``{other}`` placeholders are rendered by the front-end), ``default_text`` says what an
    empty (``None``) default means.  ``target`` is where the value goes (``"SiteOptions.margin"``).
    """

    name: str
    kind: str
    label: str
    help: str
    default: object = None
    unit: str = ""
    minimum: float | None = None
    maximum: float | None = None
    #: the lower bound excluded (> instead of >=)
    exclusive_min: bool = False
    #: the upper bound excluded (< instead of <=)
    exclusive_max: bool = False
    choices: tuple = ()
    advanced: bool = False
    group: str = ""
    target: str = ""
    sizes: tuple[int, ...] = ()
    metavar: str | None = None
    default_text: str | None = None
    #: the Processing parameter name; "" when the option has none (see :data:`CLI_ONLY`)
    parameter: str | None = None
    #: Processing parameters of a ``floats`` option declared one number each (SENSOR_W_MM, ...)
    parts: tuple[str, ...] = ()
    #: their labels
    part_labels: tuple[str, ...] = ()
    #: Processing's default where it differs from the CLI's (the custom camera shows the P1's)
    processing_default: object = None
    #: a CLI flag that switches something off (``--no-substitution``): Processing declares the
    #: positive parameter (``SUBSTITUTION``, default True)
    negated: bool = False
    #: the CLI flag may be repeated (``--mission A --mission B``)
    multiple: bool = False

    @property
    def flag(self) -> str:
        return option_flag(self.name)

    @property
    def param(self) -> str:
        """The Processing parameter name (or names joined by ``/``)."""
        if self.parts:
            return "/".join(self.parts)
        return self.name.upper() if self.parameter is None else self.parameter

    def default_string(self) -> str | None:
        """The default as the help shows it, or ``None`` when there is nothing to show."""
        if self.default_text is not None:
            return self.default_text
        if self.default is None or self.kind == "bool":
            return None
        if isinstance(self.default, tuple):
            return ",".join(f"{v:g}" for v in self.default)
        if isinstance(self.default, float):
            return f"{self.default:g}"
        return str(self.default)


def _o(name, kind, label, help, **kw) -> Option:  # noqa: A002 (the field's name)
    return Option(name, kind, label, help, **kw)


# ---------------------------------------------------------------------------------------------
# the declarations, group by group (the order is the dialog's and --help's)

_SITE = (
    _o("footprints", "vector", QT_TRANSLATE_NOOP("OvpOptions", "Building footprints"),
       QT_TRANSLATE_NOOP("OvpOptions", "Building footprints: any OGR polygon layer (GPKG, GeoJSON, Shapefile)."),
       metavar="PATH", parameter="INPUT", target="SiteInputs.footprints"),
    _o("layer", "text", QT_TRANSLATE_NOOP("OvpOptions", "Layer of a multi-layer footprint file"),
       QT_TRANSLATE_NOOP("OvpOptions", "Layer of a multi-layer footprint file."), metavar="NAME", parameter="",
       target="SiteInputs.footprints"),
    _o("height_field", "field", QT_TRANSLATE_NOOP("OvpOptions", "Height field (empty: detect)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Attribute with the building height."), metavar="NAME",
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "detect height, HEIGHT, building:height, building:levels, ..."),
       target="SiteOptions.height_field"),
    _o("default_height", "float", QT_TRANSLATE_NOOP("OvpOptions", "Default height for footprints without one (m; empty: skip them)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Height for footprints without one."), unit="m", minimum=0.0, metavar="M",
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "skip them"), target="SiteOptions.default_height"),
    _o("storey_height", "float", QT_TRANSLATE_NOOP("OvpOptions", "Storey height for storey fields (m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Metres per storey for level counts."), default=3.0, unit="m", minimum=0.0,
       exclusive_min=True, metavar="M", advanced=True, target="SiteOptions.storey_height"),
    _o("ground_elevation", "float", QT_TRANSLATE_NOOP("OvpOptions", "Ground elevation without a DTM (m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Ground height when there is no DTM."), unit="m", metavar="M", advanced=True,
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "0, or from the DSM"), target="SiteOptions.ground_elevation"),
    _o("dsm", "raster", QT_TRANSLATE_NOOP("OvpOptions", "Digital surface model (DSM)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Digital surface model raster: roofs per footprint, or a height-field model alone."),
       metavar="PATH", target="SiteInputs.dsm"),
    _o("dtm", "raster", QT_TRANSLATE_NOOP("OvpOptions", "Digital terrain model (DTM)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Digital terrain model raster: the ground."), metavar="PATH", target="SiteInputs.dtm"),
    _o("tiers", "bool", QT_TRANSLATE_NOOP("OvpOptions", "Tiers: split multi-level roofs (needs a DSM)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Split footprints whose DSM roof has several levels into stacked boxes."),
       default=False, advanced=True, target="SiteOptions.tiers"),
    _o("mesh", "file", QT_TRANSLATE_NOOP("OvpOptions", "Mesh (OBJ, PLY, GLB, glTF, STL)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Rough model mesh (OBJ, PLY, GLB/glTF, STL)."), metavar="PATH", target="SiteInputs.mesh"),
    _o("mesh_crs", "crs", QT_TRANSLATE_NOOP("OvpOptions", "Mesh CRS"),
       QT_TRANSLATE_NOOP("OvpOptions", "CRS of the mesh coordinates (e.g. EPSG:32649)."), metavar="CRS", advanced=True,
       target="SiteInputs.mesh_crs"),
    _o("mesh_origin", "floats", QT_TRANSLATE_NOOP("OvpOptions", "Mesh origin X,Y,Z (in the mesh CRS)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Offset added to the mesh coordinates, in {mesh_crs}."), sizes=(3,), metavar="X,Y,Z",
       advanced=True, target="SiteInputs.mesh_origin"),
    _o("mesh_metadata", "file", QT_TRANSLATE_NOOP("OvpOptions", "Mesh metadata.xml (ContextCapture SRS and origin)"),
       QT_TRANSLATE_NOOP("OvpOptions", "ContextCapture-style metadata.xml with SRS and SRSOrigin."), metavar="XML",
       advanced=True, target="SiteInputs.mesh_metadata"),
    _o("mesh_similarity", "floats", QT_TRANSLATE_NOOP("OvpOptions", "Mesh similarity transform S,RZ,TX,TY,TZ"),
       QT_TRANSLATE_NOOP("OvpOptions", "Similarity transform for BIM/CAD meshes: scale, rotation about z (deg), translation; "
                        "or 7 numbers S,RX,RY,RZ,TX,TY,TZ."),
       sizes=(5, 7), metavar="S,RZ,TX,TY,TZ", advanced=True, target="SiteInputs.mesh_similarity"),
    _o("mesh_up", "choice", QT_TRANSLATE_NOOP("OvpOptions", "Mesh up axis"),
       QT_TRANSLATE_NOOP("OvpOptions", "Mesh axis that points up (auto: Y for glTF/GLB, else Z)."), default="auto",
       choices=("auto", "z", "y"), advanced=True, target="SiteOptions.mesh_up"),
    _o("cityjson", "file", QT_TRANSLATE_NOOP("OvpOptions", "CityJSON file (buildings; 1.0, 1.1, 2.0)"),
       QT_TRANSLATE_NOOP("OvpOptions", "CityJSON 1.0/1.1/2.0 file: its Building objects (and their BuildingParts) are the rough "
                        "model; the ground is the lowest vertex of each building, or the DTM."),
       metavar="PATH", target="SiteInputs.cityjson"),
    _o("cityjson_crs", "crs", QT_TRANSLATE_NOOP("OvpOptions", "CityJSON CRS (when the file has no referenceSystem)"),
       QT_TRANSLATE_NOOP("OvpOptions", "CRS of the CityJSON vertices when metadata.referenceSystem is missing (e.g. EPSG:7415); "
                        "wins over the file's."), metavar="CRS", advanced=True, target="SiteInputs.cityjson_crs"),
    _o("lod", "float", QT_TRANSLATE_NOOP("OvpOptions", "CityJSON: highest LoD to use (e.g. 1.2 or 2.2; empty: the highest)"),
       QT_TRANSLATE_NOOP("OvpOptions", "CityJSON: per building the highest LoD up to this one (e.g. 1.2, 2.2)."), minimum=0.0,
       metavar="L", advanced=True, default_text=QT_TRANSLATE_NOOP("OvpOptions", "the highest it has"), target="SiteInputs.lod"),
    _o("cityjson_as", "choice", QT_TRANSLATE_NOOP("OvpOptions", "CityJSON model: mesh (the surfaces) or boxes (one per building part)"),
       QT_TRANSLATE_NOOP("OvpOptions", "CityJSON model: mesh (the surfaces as they are) or boxes (one per building part, up to "
                        "its highest vertex)."), choices=("mesh", "boxes"), default_text="mesh",
       processing_default="mesh", target="SiteInputs.cityjson_as"),
)

_SAFE_ZONE = (
    _o("margin", "float", QT_TRANSLATE_NOOP("OvpOptions", "Safety margin around the model (m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Horizontal dilation of the rough model: the safety margin."), default=5.0, unit="m",
       minimum=0.0, metavar="M", target="SiteOptions.margin"),
    _o("margin_vertical", "float", QT_TRANSLATE_NOOP("OvpOptions", "Vertical safety margin (m; empty: the margin)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Vertical dilation of the rough model."), unit="m", minimum=0.0, metavar="M", advanced=True,
       default_text="{margin}", target="SiteOptions.margin_vertical"),
    _o("min_agl", "float", QT_TRANSLATE_NOOP("OvpOptions", "Minimum flying height above ground (m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Minimum flying height above ground."), default=10.0, unit="m", minimum=0.0, metavar="M",
       target="SiteOptions.min_agl"),
    _o("extent_buffer", "float",
       QT_TRANSLATE_NOOP("OvpOptions", "Without a DSM or mesh, flights stay within this distance of the footprints "
                        "(m; empty: the viewing distance + margin + 1 m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Without a DSM or mesh, flights stay within this distance of the footprints."), unit="m",
       minimum=0.0, metavar="M", advanced=True, default_text=QT_TRANSLATE_NOOP("OvpOptions", "the viewing distance + margin + 1"),
       target="SiteOptions.extent_buffer"),
    _o("nodata_holes", "choice", QT_TRANSLATE_NOOP("OvpOptions", "Nodata holes inside a DSM or mesh"),
       QT_TRANSLATE_NOOP("OvpOptions", "Nodata holes inside a DSM or mesh: obstacles as high as the highest cell around them, "
                        "or no-fly columns."), default="highest", choices=("highest", "nofly"), advanced=True,
       target="SiteOptions.nodata_holes"),
    _o("flight_area", "vector", QT_TRANSLATE_NOOP("OvpOptions", "Allowed flight area (optional)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Polygons that flights stay inside, instead of the area the data covers less the safety "
                        "margin; where it reaches beyond the data, flights keep {min_agl} above the highest known "
                        "obstacle within 50 m."), metavar="PATH", target="SiteInputs.flight_area"),
    _o("no_fly", "vector", QT_TRANSLATE_NOOP("OvpOptions", "No-fly zones (polygons; optional floor_m, ceiling_m fields)"),
       QT_TRANSLATE_NOOP("OvpOptions", "No-fly zones: polygons that no view, leg, take-off or landing enters, kept the "
                        "safety margin away; per feature optional fields floor_m and ceiling_m (metres, measured as "
                        "{no_fly_heights} says) close only the band between them (flights pass under or over it), "
                        "ceiling_m alone from the ground up to it, neither the whole column (flights go around)."),
       metavar="PATH", target="SiteInputs.no_fly"),
    _o("no_fly_heights", "choice", QT_TRANSLATE_NOOP("OvpOptions", "No-fly floor_m/ceiling_m measured from"),
       QT_TRANSLATE_NOOP("OvpOptions", "What the no-fly zones' floor_m and ceiling_m are measured from: ground (metres above "
                        "the ground under the zone, as drone apps give heights; on uneven ground the band's floor is "
                        "taken over the lowest ground and its ceiling over the highest) or datum (the vertical datum of "
                        "the site's heights, e.g. AMSL altitudes of published airspace volumes)."), default="ground",
       choices=("ground", "datum"), advanced=True, target="SiteOptions.no_fly_heights"),
)

_CAMERA = (
    _o("camera", "choice", QT_TRANSLATE_NOOP("OvpOptions", "Camera"),
       QT_TRANSLATE_NOOP("OvpOptions", "Camera preset: P1, FC6310R, PSDK102S, IXM-RS150F, M3E, M3T, M30T, M3D, M3TD, "
                        "M4E, M4T, M4D, M4TD, or a custom camera by its parameters."), choices=tuple(CAMERAS),
       metavar="NAME", default_text=DRONE_CAMERA_TEXT, target="ViewPlanOptions.camera"),
    _o("focal_mm", "float", QT_TRANSLATE_NOOP("OvpOptions", "Custom camera: focal length (mm)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Custom camera: focal length."), unit="mm", minimum=0.0, exclusive_min=True, metavar="F",
       advanced=True, processing_default=35.0, target="ViewPlanOptions.camera"),
    _o("sensor_mm", "floats", QT_TRANSLATE_NOOP("OvpOptions", "Custom camera: sensor size (mm)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Custom camera: sensor width and height."), unit="mm", sizes=(2,), metavar="W,H",
       advanced=True, parts=("SENSOR_W_MM", "SENSOR_H_MM"), processing_default=(35.9, 24.0),
       part_labels=(QT_TRANSLATE_NOOP("OvpOptions", "Custom camera: sensor width (mm)"),
                    QT_TRANSLATE_NOOP("OvpOptions", "Custom camera: sensor height (mm)")),
       target="ViewPlanOptions.camera"),
    _o("image_px", "floats", QT_TRANSLATE_NOOP("OvpOptions", "Custom camera: image size (pixels)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Custom camera: image width and height."), unit="px", sizes=(2,), metavar="W,H",
       advanced=True, parts=("IMAGE_W_PX", "IMAGE_H_PX"), processing_default=(8192, 5460),
       part_labels=(QT_TRANSLATE_NOOP("OvpOptions", "Custom camera: image width (pixels)"),
                    QT_TRANSLATE_NOOP("OvpOptions", "Custom camera: image height (pixels)")),
       target="ViewPlanOptions.camera"),
    _o("pitch_range", "floats", QT_TRANSLATE_NOOP("OvpOptions", "Custom camera: gimbal pitch limits MIN,MAX (deg)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Custom camera: gimbal pitch limits."), unit="deg", sizes=(2,), metavar="MIN,MAX",
       advanced=True, default_text="-90,30", target="ViewPlanOptions.camera"),
)

_VIEW = (
    _o("gsd", "float", QT_TRANSLATE_NOOP("OvpOptions", "Ground sampling distance (m per pixel)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Target ground sampling distance."), unit="m/px", minimum=0.0, exclusive_min=True,
       metavar="M", default_text="0.01", processing_default=0.01, target="ViewPlanOptions.gsd"),
    _o("distance", "float", QT_TRANSLATE_NOOP("OvpOptions", "Viewing distance (m; overrides the GSD)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Viewing distance instead of a GSD."), unit="m", minimum=0.0, exclusive_min=True,
       metavar="M", target="ViewPlanOptions.distance"),
    _o("overlap", "float", QT_TRANSLATE_NOOP("OvpOptions", "Image overlap (between 0 and 1)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Image overlap for the Poisson-disk size, in (0, 1)."), default=0.85, minimum=0.0,
       exclusive_min=True, maximum=1.0, exclusive_max=True, metavar="F", target="ViewPlanOptions.overlap"),
    _o("th", "float", QT_TRANSLATE_NOOP("OvpOptions", "Reconstructability threshold TH"),
       QT_TRANSLATE_NOOP("OvpOptions", "Reconstructability every constraint point needs (level I)."), default=3.0, minimum=0.0,
       exclusive_min=True, metavar="T", target="ViewPlanOptions.t_h"),
    _o("dmax", "float", QT_TRANSLATE_NOOP("OvpOptions", "Farthest distance that counts (m; empty: twice the viewing distance)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Farthest distance that counts."), unit="m", minimum=0.0, exclusive_min=True, metavar="M",
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "2 x viewing distance"), target="ViewPlanOptions.d_max"),
    _o("seed", "int", QT_TRANSLATE_NOOP("OvpOptions", "Random seed"), QT_TRANSLATE_NOOP("OvpOptions", "Random seed."), default=0, minimum=0,
       metavar="N", target="ViewPlanOptions.seed"),
    _o("view_spacing", "float", QT_TRANSLATE_NOOP("OvpOptions", "Initial view spacing (fraction of the disk size)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Initial views at this fraction of the disk size D (1 = the paper's density)."),
       default=0.5, minimum=0.0, exclusive_min=True, metavar="F", advanced=True,
       target="ViewPlanOptions.spacing_factor"),
    _o("constraint_spacing", "float", QT_TRANSLATE_NOOP("OvpOptions", "Constraint point spacing (m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Spacing of the points the optimiser keeps reconstructable."), default=2.0, unit="m",
       minimum=0.0, exclusive_min=True, metavar="M", advanced=True, target="ViewPlanOptions.constraint_spacing"),
    _o("ground_constraint_spacing", "float", QT_TRANSLATE_NOOP("OvpOptions", "Ground constraint point spacing (m; empty: the constraint spacing)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Spacing of constraint points on open ground (4 plans faster, with more ground below "
                        "level I)."), unit="m", minimum=0.0, exclusive_min=True, metavar="M", advanced=True,
       default_text="{constraint_spacing}", target="ViewPlanOptions.ground_constraint_spacing"),
    _o("evaluation_spacing", "float", QT_TRANSLATE_NOOP("OvpOptions", "Evaluation point spacing (m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Spacing of the independent evaluation points."), default=1.5, unit="m", minimum=0.0,
       exclusive_min=True, metavar="M", advanced=True, target="ViewPlanOptions.evaluation_spacing"),
    _o("ground_margin", "float", QT_TRANSLATE_NOOP("OvpOptions", "Ground sampled around the buildings (m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Sample the ground within this distance of the buildings."), default=20.0, unit="m",
       minimum=0.0, metavar="M", advanced=True, target="ViewPlanOptions.ground_margin"),
    _o("max_agl", "float", QT_TRANSLATE_NOOP("OvpOptions", "Highest view above the ground (m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Highest view above the ground."), default=200.0, unit="m", minimum=0.0,
       exclusive_min=True, metavar="M", advanced=True, target="ViewOptions.max_agl"),
    _o("no_substitution", "bool", QT_TRANSLATE_NOOP("OvpOptions", "Substitute better neighbouring views (step 2)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Skip the optimiser's step 2 (substituting better neighbouring views)."), default=False,
       negated=True, parameter="SUBSTITUTION", advanced=True, target="OptimizeOptions.substitute"),
    _o("optimize_rounds", "int", QT_TRANSLATE_NOOP("OvpOptions", "Rounds of step 1 again after step 2, then step 2 (0: one pass)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Run step 1 again after step 2, then step 2, up to this many times (0 = one pass)."),
       default=2, minimum=0, metavar="N", advanced=True, target="OptimizeOptions.rounds"),
    _o("reseed_rounds", "int", QT_TRANSLATE_NOOP("OvpOptions", "Reseed rounds: drop every third view, add views again (0: none)"),
       QT_TRANSLATE_NOOP("OvpOptions", "After the rounds, this many times: drop every third kept view, add views again "
                        "where points fall short, then steps 1 and 2; kept when it ends with fewer views (0 = none: "
                        "faster, more photos)."),
       default=2, minimum=0, metavar="N", advanced=True, target="OptimizeOptions.reseed_rounds"),
    _o("focus", "vector", QT_TRANSLATE_NOOP("OvpOptions", "Focus areas (polygons with optional t_h, gsd_m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Focus area polygons: the points inside a feature get its t_h field as their "
                        "reconstructability threshold and the views aimed at them its gsd_m field as their GSD (empty "
                        "fields: the plan's); levels are reported per area too."),
       metavar="PATH", target="ViewPlanOptions.focus"),
)

_PARALLEL = (
    _o("workers", "int", QT_TRANSLATE_NOOP("OvpOptions", "Dask worker processes for the zones (empty: automatic; 0: in this process)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Dask worker processes for the zones (0 = plan the zones one after another in this "
                        "process)."), minimum=0, metavar="N", advanced=True,
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "a local cluster of one per core when Dask is installed and the site is large"),
       target="EngineOptions.workers"),
    _o("threads_per_worker", "int", QT_TRANSLATE_NOOP("OvpOptions", "Threads of each Dask worker"),
       QT_TRANSLATE_NOOP("OvpOptions", "Threads of each Dask worker."), minimum=1, metavar="N", advanced=True, default_text="1",
       target="EngineOptions.threads_per_worker"),
    _o("scheduler", "text", QT_TRANSLATE_NOOP("OvpOptions", "Running Dask scheduler (tcp://host:8786; empty: a local cluster)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Use a running Dask scheduler (tcp://host:8786) instead of a local cluster."),
       metavar="ADDRESS", advanced=True, target="EngineOptions.scheduler"),
    _o("zone_halo", "float", QT_TRANSLATE_NOOP("OvpOptions", "Zone halo (m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "A zone's optimiser may also keep views made for model points this far outside it (0: its "
                        "own only; the next zones' views count for its border points once the zones are merged)."),
       default=0.0, unit="m", minimum=0.0, metavar="M", advanced=True, target="ViewPlanOptions.halo"),
    _o("memory_budget", "float", QT_TRANSLATE_NOOP("OvpOptions", "Memory budget of the run (GB; empty: 60 % of the RAM)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Memory the run may take; a zone whose visibility (estimated before allocating) exceeds "
                        "its share is split into smaller parts."), unit="GB", minimum=0.0, exclusive_min=True,
       metavar="GB", advanced=True, default_text=QT_TRANSLATE_NOOP("OvpOptions", "60 % of the RAM"),
       target="ViewPlanOptions.max_memory_gb"),
)

_FLIGHTS = (
    _o("drones", "int", QT_TRANSLATE_NOOP("OvpOptions", "Number of drones (zones)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Number of drones = zones."), default=1, minimum=1, metavar="N",
       target="FlightPlanOptions.n_drones"),
    _o("drone", "choice", QT_TRANSLATE_NOOP("OvpOptions", "Drone"),
       QT_TRANSLATE_NOOP("OvpOptions", "Drone preset: P4RTK, M300, M350, M400, M3E, M4E, M4T, M3D, M3TD, M4D, M4TD, "
                        "QUAD."), default="M300", choices=tuple(DRONES),
       metavar="NAME", target="FlightPlanOptions.drone"),
    _o("zones", "vector", QT_TRANSLATE_NOOP("OvpOptions", "Your own zones (polygons; empty: automatic)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Your own zone polygons (a vector layer) instead of automatic zones."), metavar="PATH",
       target="FlightPlanOptions.user_zones"),
    _o("takeoff", "vector", QT_TRANSLATE_NOOP("OvpOptions", "Take-off points (one for all zones or one per zone)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Take-off point(s): a point layer (one per zone, or one for all) or LON,LAT."),
       metavar="PATH|LON,LAT", target="FlightPlanOptions.takeoffs"),
    _o("endurance_min", "float", QT_TRANSLATE_NOOP("OvpOptions", "Battery endurance (min; empty: the drone's)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Battery endurance."), unit="min", minimum=0.0, exclusive_min=True, metavar="M",
       advanced=True, default_text=QT_TRANSLATE_NOOP("OvpOptions", "from the drone preset"), target="Drone.endurance_min"),
    _o("reserve_min", "float", QT_TRANSLATE_NOOP("OvpOptions", "Battery reserve at landing (min; empty: the drone's)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Battery reserve at landing."), unit="min", minimum=0.0, metavar="M", advanced=True,
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "from the drone preset"), target="Drone.reserve_min"),
    _o("speed", "float", QT_TRANSLATE_NOOP("OvpOptions", "Cruise speed (m/s; empty: the drone's)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Cruise speed."), unit="m/s", minimum=0.0, exclusive_min=True, metavar="M/S",
       advanced=True, default_text=QT_TRANSLATE_NOOP("OvpOptions", "from the drone preset"), target="FlightOptions.speed"),
    _o("photo_interval", "float", QT_TRANSLATE_NOOP("OvpOptions", "Seconds between photos on survey legs"),
       QT_TRANSLATE_NOOP("OvpOptions", "Seconds between interpolated photos on survey legs."), default=3.0, unit="s",
       minimum=0.0, exclusive_min=True, metavar="S", advanced=True, target="FlightOptions.photo_interval_s"),
    _o("shot_time", "float", QT_TRANSLATE_NOOP("OvpOptions", "Hover at every view for the shot (s; empty: shoot on the move)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Hover this long at every view for the shot, instead of shooting on the move "
                                       "(slowing down through each view so that the motion blur stays under half a "
                                       "pixel, and hovering only where the turn to the view needs it)."),
       unit="s", minimum=0.0, metavar="S", advanced=True,
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "shoot on the move"), target="FlightOptions.shot_time_s"),
    _o("exposure_s", "float", QT_TRANSLATE_NOOP("OvpOptions", "Exposure time of the photos (s; empty: the camera's)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Exposure time the photos are shot with: the speed through a view is "
                                       "0.5 pixel x GSD / exposure."),
       unit="s", minimum=0.0, exclusive_min=True, metavar="S", advanced=True,
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "from the camera preset, 1/1000 s"), target="FlightOptions.exposure_s"),
    _o("subzone_area", "float", QT_TRANSLATE_NOOP("OvpOptions", "Building footprint per sub-zone (m2)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Building footprint per sub-zone."), default=20000.0, unit="m²", minimum=0.0,
       exclusive_min=True, metavar="M2", advanced=True, target="ZoneOptions.subzone_building_area"),
)

_MISSIONS = (
    _o("formats", "text", QT_TRANSLATE_NOOP("OvpOptions", "Mission formats (empty: every one the drone can fly)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Mission formats, comma-separated: kml, wpml (DJI KMZ), plan (QGroundControl), wpl (QGC WPL "
                        "110), or all; auto = all the drone and camera can fly (wpml only for DJI drone/payload "
                        "presets)."), default="auto", metavar="LIST", target="ExportSettings.formats"),
    _o("firmware", "choice", QT_TRANSLATE_NOOP("OvpOptions", "Autopilot of the .plan and .waypoints files"),
       QT_TRANSLATE_NOOP("OvpOptions", "Autopilot of the .plan/.waypoints files."), default="px4", choices=("px4", "ardupilot"),
       target="ExportSettings.firmware"),
    _o("height_ref", "choice", QT_TRANSLATE_NOOP("OvpOptions", "Heights in the mission files"),
       QT_TRANSLATE_NOOP("OvpOptions", "Heights in the mission files: relative to the take-off point's ground, egm96 "
                        "(orthometric/AMSL) or wgs84 (ellipsoidal; DJI WPML and KML only); absolute heights need the "
                        "vertical datum of the site's heights and an EGM96 geoid grid."), default="relative",
       choices=("relative", "egm96", "wgs84"), target="ExportSettings.height_ref"),
    _o("vertical_datum", "choice", QT_TRANSLATE_NOOP("OvpOptions", "Vertical datum of the site's heights"),
       QT_TRANSLATE_NOOP("OvpOptions", "Datum of the site's heights (DSM/DTM/footprint/mesh)."), choices=("egm96", "wgs84"),
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "from a compound or 3D input CRS, else unknown"),
       advanced=True, processing_default="unknown", target="ExportSettings.vertical_datum"),
    _o("geoid", "file", QT_TRANSLATE_NOOP("OvpOptions", "EGM96 geoid grid (.gtx or GeoTIFF; empty: the system's)"),
       QT_TRANSLATE_NOOP("OvpOptions", "EGM96 geoid grid (.gtx or GeoTIFF)."), metavar="PATH", advanced=True,
       default_text="/usr/share/proj/egm96_15.gtx", target="ExportSettings.geoid"),
)

_BASELINE = (
    _o("camera", "choice", QT_TRANSLATE_NOOP("OvpOptions", "Camera"),
       QT_TRANSLATE_NOOP("OvpOptions", "Camera preset: P1, FC6310R, M3E, M3T, M30T, M3D, M3TD, M4E, M4T, M4D, M4TD (one "
                        "camera), PSDK102S, IXM-RS150F (five lenses)."),
       choices=tuple(CAMERAS), metavar="NAME", default_text=DRONE_CAMERA_TEXT, target="BaselineOptions.camera"),
    _o("pattern", "choice", QT_TRANSLATE_NOOP("OvpOptions", "Grid pattern"),
       QT_TRANSLATE_NOOP("OvpOptions", "penta: nadir + 4 obliques from every station in one pass; single: a nadir pass and four "
                        "oblique passes (gimbal -45°)."), choices=("penta", "single"),
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "penta for PSDK102S and IXM-RS150F, else single"),
       target="BaselineOptions.pattern"),
    _o("gsd", "float", QT_TRANSLATE_NOOP("OvpOptions", "Ground sampling distance (m per pixel)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Nadir GSD on the ground, as ovp plan's."), default=0.01, unit="m/px", minimum=0.0,
       exclusive_min=True, metavar="M", target="BaselineOptions.gsd"),
    _o("overlap", "text", QT_TRANSLATE_NOOP("OvpOptions", "Forward and side overlap F,S (%)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Forward and side overlap in percent (the usual grid defaults; the paper's oblique flights "
                        "used 85,85)."), default="80,70", unit="%", metavar="F,S",
       target="BaselineOptions.forward"),
    _o("line_heading", "float", QT_TRANSLATE_NOOP("OvpOptions", "Heading of the grid lines (deg)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Heading of the lines, degrees clockwise from north."), unit="deg", metavar="DEG",
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "along the site's longest side"), target="BaselineOptions.heading_deg"),
    _o("buffer", "float", QT_TRANSLATE_NOOP("OvpOptions", "Grid buffer beyond the buildings (m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "How far the grid reaches beyond the buildings."), unit="m", minimum=0.0, metavar="M",
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "the flight height x tan 45°, so the obliques see the outer facades"),
       target="BaselineOptions.buffer"),
    _o("max_agl", "float", QT_TRANSLATE_NOOP("OvpOptions", "Highest flight above the ground (m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Highest flight above the ground."), default=200.0, unit="m", minimum=0.0,
       exclusive_min=True, metavar="M", target="BaselineOptions.max_agl"),
)

#: the evaluation options of ``ovp baseline`` (those of the view group, as ovp plan uses them)
_BASELINE_EVALUATION = ("th", "dmax", "seed", "evaluation_spacing", "ground_margin")

_EVALUATE = (
    _o("mission", "files", QT_TRANSLATE_NOOP("OvpOptions", "Mission files"),
       QT_TRANSLATE_NOOP("OvpOptions", "Mission file (.kmz, .plan, .waypoints, .kml) or a folder of them."), metavar="FILE|DIR",
       multiple=True, target="score_poses.missions"),
    _o("views", "vector", QT_TRANSLATE_NOOP("OvpOptions", "Views layer"),
       QT_TRANSLATE_NOOP("OvpOptions", "A views layer (PointZ + heading_deg, pitch_deg) as ovp views/plan write it."),
       metavar="GPKG", parameter="POSES", target="score_poses.views"),
    # a parameter of its own in Processing: PHOTOS is the photos output layer of ovp:evaluate
    _o("photos", "folder", QT_TRANSLATE_NOOP("OvpOptions", "Folder of photos (JPEG)"),
       QT_TRANSLATE_NOOP("OvpOptions", "A folder of JPEGs whose poses are scored: their EXIF GPS position and camera, "
                        "and the gimbal angles and altitudes of the DJI XMP packet."),
       metavar="DIR", parameter="PHOTO_FOLDER", target="read_photos.path"),
    _o("views_layer", "text", QT_TRANSLATE_NOOP("OvpOptions", "Layer of the views file"),
       QT_TRANSLATE_NOOP("OvpOptions", "Layer of the views file."), default="views", metavar="NAME", parameter="",
       target="score_poses.views"),
    _o("vertical_datum", "choice", QT_TRANSLATE_NOOP("OvpOptions", "Vertical datum of the site's heights"),
       QT_TRANSLATE_NOOP("OvpOptions", "Datum of the site's heights."), choices=("egm96", "wgs84"),
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "from a compound or 3D input CRS, else taken as the missions'"),
       advanced=True, processing_default="unknown", target="score_poses.vertical_datum"),
    _o("geoid", "file", QT_TRANSLATE_NOOP("OvpOptions", "EGM96 geoid grid (empty: the system's)"),
       QT_TRANSLATE_NOOP("OvpOptions", "EGM96 geoid grid for missions whose absolute heights are in another datum than the "
                        "site's."), metavar="PATH", default_text="/usr/share/proj/egm96_15.gtx",
       advanced=True, target="score_poses.geoid"),
    _o("home_tolerance", "float", QT_TRANSLATE_NOOP("OvpOptions", "Home height tolerance (m)"),
       QT_TRANSLATE_NOOP("OvpOptions", "A declared home height further than this from the site's ground at home is flagged."),
       default=2.0, unit="m", minimum=0.0, metavar="M", advanced=True, target="ScoreOptions.home_tolerance_m"),
    _o("fail_unsafe", "bool", QT_TRANSLATE_NOOP("OvpOptions", "Exit with status 3 when the audit finds a problem"),
       QT_TRANSLATE_NOOP("OvpOptions", "Exit with status 3 when the audit finds a problem."), default=False, parameter="",
       target="cli.exit_status"),
)

_COMPARE = (
    _o("plans", "folders", QT_TRANSLATE_NOOP("OvpOptions", "Plan folders"),
       QT_TRANSLATE_NOOP("OvpOptions", "Plan folders, each with report.json and site.gpkg."), metavar="DIR",
       target="write_report.plans"),
    _o("names", "text", QT_TRANSLATE_NOOP("OvpOptions", "Labels (comma-separated)"),
       QT_TRANSLATE_NOOP("OvpOptions", "One label per plan (default: the folder names); KIND:LABEL also sets the family drawn as "
                        "one line in the trade-off curve."), metavar="A,B,...", target="load_plan.name"),
    _o("th", "float", QT_TRANSLATE_NOOP("OvpOptions", "Reference reconstructability threshold TH (empty: the first plan's)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Reference t_h of the levels."), minimum=0.0, exclusive_min=True, metavar="T",
       default_text=QT_TRANSLATE_NOOP("OvpOptions", "the first plan's t_h"), target="ReportOptions.t_h"),
)


#: a supplementary plan of ``ovp plan`` (and ``ovp:planflights``/``ovp:fullpipeline``)
_SUPPLEMENT = (
    _o("existing", "files", QT_TRANSLATE_NOOP("OvpOptions", "Existing missions (a supplementary flight)"),
       QT_TRANSLATE_NOOP("OvpOptions", "Mission files or folders of the flights already flown (any format ovp evaluate reads), "
                        "or folders of their photos (JPEGs with EXIF GPS and DJI XMP): their photos count as views already "
                        "taken, and the plan adds only the views that the points they leave below level I need, as missions "
                        "of their own."),
       metavar="FILE|DIR", multiple=True, target="plan_site.existing"),
)


def _pick(options: Iterable[Option], names: Iterable[str]) -> tuple[Option, ...]:
    by_name = {o.name: o for o in options}
    return tuple(by_name[n] for n in names)


def _in_group(options: Iterable[Option], name: str) -> tuple[Option, ...]:
    from dataclasses import replace

    return tuple(replace(o, group=name) for o in options)


#: the option groups: ``{group: (Option, ...)}``, in --help and dialog order
GROUPS: dict[str, tuple[Option, ...]] = {
    "site": _in_group(_SITE, "site"),
    "safe_zone": _in_group(_SAFE_ZONE, "safe_zone"),
    "camera": _in_group(_CAMERA, "camera"),
    "view": _in_group(_VIEW, "view"),
    "scoring": _in_group(_pick(_VIEW, ("gsd", "distance", "th", "dmax", "seed", "evaluation_spacing",
                                        "ground_margin")), "scoring"),
    "parallel": _in_group(_PARALLEL, "parallel"),
    "flights": _in_group(_FLIGHTS, "flights"),
    "missions": _in_group(_MISSIONS, "missions"),
    "baseline": _in_group(_BASELINE, "baseline"),
    "baseline_evaluation": _in_group(_pick(_VIEW, _BASELINE_EVALUATION), "baseline_evaluation"),
    "evaluate": _in_group(_EVALUATE, "evaluate"),
    "compare": _in_group(_COMPARE, "compare"),
    "supplement": _in_group(_SUPPLEMENT, "supplement"),
}

#: CLI group titles
GROUP_TITLES = {
    "site": "site inputs (footprints [+ DSM/DTM], a DSM alone, a mesh, or CityJSON [+ DTM])",
    "safe_zone": "safe-flying zone",
    "camera": "camera (a preset, or a custom camera by its parameters)",
    "view": "view planning",
    "scoring": "scoring",
    "parallel": "zones in parallel (Dask distributed, the 'dask' extra)",
    "flights": "zones and flights",
    "missions": "mission files",
    "baseline": "oblique grid",
    "baseline_evaluation": "evaluation (as ovp plan: same seed, same points)",
    "evaluate": "poses to evaluate, mission heights and safety",
    "compare": "plans to compare",
    "supplement": "supplementary flight (views already taken)",
}

#: the groups of each ``ovp`` command
COMMAND_GROUPS = {
    "roughmodel": ("site", "safe_zone"),
    "views": ("site", "safe_zone", "camera", "view", "parallel"),
    "plan": ("site", "safe_zone", "camera", "view", "parallel", "flights", "missions", "supplement"),
    "baseline": ("site", "safe_zone", "baseline", "baseline_evaluation", "flights", "missions"),
    "evaluate": ("site", "safe_zone", "camera", "view", "parallel", "evaluate"),
    "compare": ("compare",),
}

#: the groups each ``ovp:`` algorithm declares in full (others pick options, see the modules)
ALGORITHM_GROUPS = {
    "roughmodel": ("site", "safe_zone"),
    "planviews": ("site", "safe_zone", "camera", "view", "parallel"),
    "planflights": ("site", "safe_zone", "camera", "view", "parallel", "flights", "supplement"),
    "fullpipeline": ("site", "safe_zone", "camera", "view", "parallel", "flights", "missions", "supplement"),
    "evaluate": ("site", "safe_zone", "camera", "scoring"),
    # the flights group as the grid flies it (core.evaluation.baseline.baseline_flights: SHOT_TIME 0)
    "baseline": COMMAND_GROUPS["baseline"],
}

#: options with no Processing parameter, and why
CLI_ONLY = {
    "layer": "a Processing source picks its layer itself (path|layername=...)",
    "views_layer": "the POSES source picks its layer itself",
    "fail_unsafe": "an exit status; Processing has the AUDIT_OK output instead",
}

#: Processing parameters that are not options of the CLI (the custom camera is CAMERA=Custom)
PROCESSING_ONLY = ("MISSION_FOLDER",)

#: fields of the core options dataclasses that are internal tuning, deliberately not exposed
INTERNAL_FIELDS = {
    # rough model heuristics (core/roughmodel): tuned on the test sites, not per project
    "SiteOptions": ("tier_gap", "tier_min_fraction", "tier_min_area", "roof_percentile", "min_cells", "ground_ring",
                    "grid_cell", "object_height", "ground_pad", "spike_max_area", "spike_jump",
                    "obstacle_min_height", "pit_depth", "pit_window", "pit_percentile", "extra"),
    # the candidate view set of the paper (tilts, azimuths, distance factors) and its dedup
    "ViewOptions": ("tilts_deg", "azimuths", "distance_factors", "duplicate_distance", "duplicate_angle_deg"),
    # step 2's neighbourhood; the floor of the points below t_h (0.5; 0 is the paper's exclusion); the
    # sweep over the parts' borders (on; off only to measure what it removes) and how much of the
    # points' margin above t_h a reseed round may cost
    "OptimizeOptions": ("neighbour_radius", "neighbour_angle_deg", "keep_below", "border_sweep",
                        "reseed_margin_loss"),
    # the memory part size; camera/views/optimize are nested options with their own Options
    "ViewPlanOptions": ("part_pairs", "views", "optimize"),
    # zoning geometry tolerances
    "ZoneOptions": ("cut_axis", "grow_extent", "grow_margin", "overlap_tolerance_m2", "border_margin",
                    "balance_tolerance"),
    # per-mission limits come from the drone and the autopilot (missions.export.flight_limits);
    # the GSD at the views' distance and the camera's least photo interval from the camera
    # and the views (request._on_the_move); the half-pixel blur is the rule
    "FlightOptions": ("clearance", "max_views", "max_waypoints", "min_spacing", "max_items", "items_per_view",
                      "split_leg_m", "items_fixed", "gsd_m", "min_interval_s", "blur_px"),
    # nested options and the separation rule's internals
    "FlightPlanOptions": ("flight", "zones", "cluster", "seed", "separate", "max_view_shift", "keep_order"),
    # the grid's tilt is the 45° of oblique grids; t_h, d_max, seed, evaluation_spacing and
    # ground_margin are the view group's options (th, dmax, ...)
    "BaselineOptions": ("tilt_deg", "side", "t_h", "d_max", "seed", "evaluation_spacing", "ground_margin"),
    # audit and hole rules
    "ScoreOptions": ("open_ground_height_m", "far_factor", "far_share", "audit_step_m", "hole_link",
                     "hole_min_points", "facade_strip_m"),
    "EngineOptions": ("min_parallel_pairs",),
    # the report's figure settings
    "ReportOptions": ("max_points", "facade_buildings", "dpi", "seed", "hist_low"),
}


def _canonical() -> dict[str, Option]:
    out: dict[str, Option] = {}
    for opts in GROUPS.values():
        for o in opts:
            out.setdefault(o.name, o)
    return out


#: every option by name (its first declaration; a group may declare a variant of the same name,
#: e.g. ``ovp baseline``'s ``overlap`` in percent)
OPTIONS: dict[str, Option] = _canonical()


def group(name: str) -> tuple[Option, ...]:
    """The options of a group."""
    return GROUPS[name]


def option(name: str, group_name: str | None = None) -> Option:
    """The option ``name`` (of ``group_name`` when given)."""
    if group_name is None:
        return OPTIONS[name]
    return {o.name: o for o in GROUPS[group_name]}[name]


def parameter_name(name: str) -> str:
    """The Processing parameter of option ``name`` (its NAME when it is not an option)."""
    o = OPTIONS.get(name)
    if o is None:
        return name.upper()
    if o.negated:
        return f"{o.param}=false"
    return o.param or name.upper()


_PLACEHOLDER = re.compile(r"\{([a-z][a-z0-9_]*)\}")


def render(text: str, name: Callable[[str], str] = option_flag) -> str:
    """``text`` with its ``{option}`` placeholders rendered by ``name`` (notes, help texts)."""
    return _PLACEHOLDER.sub(lambda m: name(m.group(1)), str(text))


# ---------------------------------------------------------------------------------------------
# one check for both front-ends


def _number_text(value: float) -> str:
    return f"{value:g}"


def coerce(opt: Option, value):
    """``value`` (a Python value or a string, as qgis_process passes them) as the option's type,
    checked against its range and choices; ``None`` and ``""`` are "not given" (``None``).

    Raises
    ------
    InputError
        naming the option as ``{name}``, with ``param=name``.
    """
    if value is None or (isinstance(value, str) and not value.strip()):
        return None
    p = "{" + opt.name + "}"
    unit = f" {opt.unit}" if opt.unit else ""
    if opt.kind in ("float", "int"):
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise InputError(f"{p} must be a number, got {value!r}", param=opt.name) from None
        if not math.isfinite(v):
            raise InputError(f"{p} must be a finite number, got {value!r}", param=opt.name)
        if opt.kind == "int":
            if v != int(v):
                raise InputError(f"{p} must be a whole number, got {value!r}", param=opt.name)
            v = int(v)
        lo, hi = opt.minimum, opt.maximum
        if lo is not None and hi is not None and opt.exclusive_min and opt.exclusive_max and not lo < v < hi:
            raise InputError(f"{p} must be in ({_number_text(lo)}, {_number_text(hi)}), got {_number_text(v)}",
                             param=opt.name)
        if lo is not None and (v <= lo if opt.exclusive_min else v < lo):
            op = ">" if opt.exclusive_min else ">="
            if hi is not None:
                raise InputError(f"{p} must be {op} {_number_text(lo)} and <= {_number_text(hi)}{unit}, "
                                 f"got {_number_text(v)}", param=opt.name)
            raise InputError(f"{p} must be {op} {_number_text(lo)}{unit}, got {_number_text(v)}", param=opt.name)
        if hi is not None and (v >= hi if opt.exclusive_max else v > hi):
            raise InputError(f"{p} must be <= {_number_text(hi)}{unit}, got {_number_text(v)}", param=opt.name)
        return v
    if opt.kind == "floats":
        if isinstance(value, str):
            try:
                vals = tuple(float(v) for v in value.replace(" ", "").replace(";", ",").split(","))
            except ValueError:
                raise InputError(f"{p} must be comma-separated numbers {opt.metavar}, got {value!r}",
                                 param=opt.name) from None
        else:
            vals = tuple(float(v) for v in value)
        if len(vals) not in opt.sizes:
            raise InputError(f"{p} takes {' or '.join(map(str, opt.sizes))} numbers ({opt.metavar}), got {value!r}",
                             param=opt.name)
        if not all(math.isfinite(v) for v in vals):
            raise InputError(f"{p} must be finite numbers, got {value!r}", param=opt.name)
        return vals
    if opt.kind == "bool":
        if isinstance(value, str):
            return value.strip().lower() in ("1", "true", "yes", "on")
        return bool(value)
    if opt.kind == "choice" and opt.choices:
        text = str(value).strip()
        if text not in opt.choices:
            raise InputError(f"{p} must be one of {', '.join(opt.choices)}, got {text!r}", param=opt.name)
        return text
    return value


@dataclass(frozen=True)
class _Rule:
    kind: str  # "exclusive" or "needs"
    a: str
    b: str
    message: str = field(default="")


#: the cross-option rules of the site inputs, for both front-ends
RULES = (
    _Rule("exclusive", "footprints", "mesh"),
    _Rule("exclusive", "cityjson", "footprints"),
    _Rule("exclusive", "cityjson", "mesh"),
    _Rule("exclusive", "mesh_origin", "mesh_metadata"),
    _Rule("exclusive", "gsd", "distance"),
    _Rule("needs", "cityjson_crs", "cityjson"),
    _Rule("needs", "lod", "cityjson"),
    _Rule("needs", "cityjson_as", "cityjson"),
    _Rule("needs", "mesh_crs", "mesh"),
    _Rule("needs", "mesh_origin", "mesh"),
    _Rule("needs", "mesh_metadata", "mesh"),
    _Rule("needs", "mesh_similarity", "mesh"),
)


def check_rules(given: Mapping[str, object], skip: Iterable[str] = ()) -> None:
    """Check the cross-option rules on the options that were given (``None``/``False``: not given).

    ``skip``: option names whose value is a default, not the user's (``mesh_up`` is ``auto``
    unless asked).
    """
    skip = set(skip)

    def has(name: str) -> bool:
        v = given.get(name)
        return name not in skip and v is not None and v is not False and v != ""

    for rule in RULES:
        a, b = rule.a, rule.b
        if rule.kind == "exclusive" and has(a) and has(b):
            raise InputError(f"give {{{a}}} or {{{b}}}, not both", param=a)
        if rule.kind == "needs" and has(a) and not has(b):
            metavar = OPTIONS[b].metavar
            raise InputError(f"{{{a}}} needs {{{b}}}" + (f" {metavar}" if metavar else ""), param=a)


def check_takeoff_count(n_takeoffs: int, n_drones: int, n_user_zones: int | None = None) -> None:
    """The take-off rule: one point for all zones, or one per zone (``{drones}`` zones, or the
    polygons of ``{zones}`` when the user drew them).

    The count is known once the take-off layer is read; :class:`~.plan.FlightPlanOptions`
    checks it when it is made, which both front-ends do before planning or writing anything.
    """
    n_zones = n_drones if n_user_zones is None else n_user_zones
    if n_zones < 1 or n_takeoffs in (1, n_zones):
        return  # no zones: the zones' own check says so
    which = f"{{drones}} {n_zones}" if n_user_zones is None else "the polygons of {zones}"
    raise InputError(
        f"{{takeoff}}: {n_takeoffs} points for {n_zones} zones ({which}); give one point for all zones "
        "or one per zone", param="takeoff"
    )


# ---------------------------------------------------------------------------------------------
# the command line


def cli_help(opt: Option) -> str:
    """The ``--help`` text of ``opt``: its help with flags, its unit and its default."""
    text = render(opt.help).rstrip(".")
    if opt.unit and opt.kind in ("float", "int", "floats"):
        text += f" [{opt.unit}]"
    default = opt.default_string()
    if default is not None:
        text += f" (default: {render(default)})"
    return text.replace("%", "%%")


def _floats_type(opt: Option):
    import argparse

    def parse(text: str) -> tuple[float, ...]:
        try:
            return coerce(opt, text)
        except InputError as exc:
            raise argparse.ArgumentTypeError(exc.render(option_flag)) from None

    return parse


def _number_type(opt: Option):
    import argparse

    def parse(text: str):
        try:
            float(text)
        except ValueError:
            raise argparse.ArgumentTypeError(f"invalid {opt.kind} value: {text!r}") from None
        if opt.kind == "int":
            try:
                return int(text)
            except ValueError:
                raise argparse.ArgumentTypeError(f"invalid int value: {text!r}") from None
        return float(text)

    return parse


def add_arguments(container, options: Iterable[Option], exclusive: Iterable[tuple[str, str]] = ()) -> None:
    """Add ``options`` as flags to an argparse parser or argument group.

    The values are checked by the commands (:func:`coerce` / the core's options); argparse only
    parses their type, so that the error is the pipeline's one line.  ``exclusive`` pairs become
    argparse mutually exclusive groups.
    """
    pairs = {a: b for a, b in exclusive}
    pending: dict[str, object] = {}
    for opt in options:
        target = container
        partner = next((a for a, b in pairs.items() if b == opt.name), None)
        if opt.name in pairs:
            target = pending[opt.name] = container.add_mutually_exclusive_group()
        elif partner is not None:
            target = pending[partner]
        kw: dict = {"help": cli_help(opt), "dest": opt.name}
        if opt.kind == "bool":
            kw["action"] = "store_true"
        else:
            if opt.metavar:
                kw["metavar"] = opt.metavar
            if opt.kind in ("float", "int"):
                kw["type"] = _number_type(opt)
            elif opt.kind == "floats":
                kw["type"] = _floats_type(opt)
            if opt.kind == "choice" and opt.choices and not opt.metavar:
                kw["choices"] = opt.choices
            if opt.default is not None:
                kw["default"] = opt.default
            if opt.multiple:
                kw["action"] = "append"
            if opt.kind == "folders":
                kw["nargs"] = "+"
        target.add_argument(opt.flag, **kw)
