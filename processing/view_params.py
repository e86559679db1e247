"""The camera and view-planning parameters shared by every algorithm that plans views
(``ovp:planviews``, ``ovp:planflights``): one declaration and one reader, so they cannot drift.

The parameters (``CAMERA`` ... ``IMAGE_H_PX``) become a core
:class:`~ovp_planner.core.views.planning.ViewPlanOptions`, checked before any site is built.
"""

from __future__ import annotations

from qgis.core import QgsProcessingAlgorithm, QgsProcessingParameterEnum

from ..core.camera import CAMERAS
from ..core.errors import InputError
from . import options as popt

__all__ = [
    "ViewParameterNames",
    "ViewParameters",
    "CUSTOM_CAMERA",
    "CAMERA_CHOICES",
    "DEFAULT_CAMERA",
    "add_choice",
    "views_layer",
]

#: the CAMERA choice that uses FOCAL_MM, SENSOR_W_MM, SENSOR_H_MM, IMAGE_W_PX, IMAGE_H_PX
CUSTOM_CAMERA = "Custom"
#: CAMERA values: the core's presets, then Custom (static strings: ``CAMERA=P1`` in qgis_process)
CAMERA_CHOICES = [*CAMERAS, CUSTOM_CAMERA]
#: the camera of an empty CAMERA where the algorithm has no DRONE (else the drone's own)
DEFAULT_CAMERA = "P1"


def views_layer(model, views):
    """``core.views.planning.views_layer`` with headings in [0, 360).

    The core rounds headings to 3 decimals, so one just below 360 becomes 360.0; that is 0.
    """
    from ..core.views.planning import views_layer as core_views_layer

    layer = core_views_layer(model, views)
    layer.columns["heading_deg"] = [h % 360.0 for h in layer.columns["heading_deg"]]
    return layer


def add_choice(alg, name, description, options, default) -> None:
    """Add a required single choice to ``alg`` whose value is the option string itself (so
    qgis_process takes ``NAME=M300``)."""
    alg.addParameter(
        QgsProcessingParameterEnum(name, description, options=options, defaultValue=default, usesStaticStrings=True)
    )


class ViewParameterNames:
    """The camera and view parameter names as class constants (a mixin for the algorithms)."""

    CAMERA = "CAMERA"
    FOCAL_MM = "FOCAL_MM"
    SENSOR_W_MM = "SENSOR_W_MM"
    SENSOR_H_MM = "SENSOR_H_MM"
    IMAGE_W_PX = "IMAGE_W_PX"
    IMAGE_H_PX = "IMAGE_H_PX"
    PITCH_RANGE = "PITCH_RANGE"
    GSD = "GSD"
    DISTANCE = "DISTANCE"
    OVERLAP = "OVERLAP"
    TH = "TH"
    DMAX = "DMAX"
    SEED = "SEED"
    VIEW_SPACING = "VIEW_SPACING"
    CONSTRAINT_SPACING = "CONSTRAINT_SPACING"
    GROUND_CONSTRAINT_SPACING = "GROUND_CONSTRAINT_SPACING"
    EVALUATION_SPACING = "EVALUATION_SPACING"
    GROUND_MARGIN = "GROUND_MARGIN"
    MAX_AGL = "MAX_AGL"
    SUBSTITUTION = "SUBSTITUTION"
    OPTIMIZE_ROUNDS = "OPTIMIZE_ROUNDS"
    RESEED_ROUNDS = "RESEED_ROUNDS"
    FOCUS = "FOCUS"
    WORKERS = "WORKERS"
    THREADS_PER_WORKER = "THREADS_PER_WORKER"
    SCHEDULER = "SCHEDULER"
    ZONE_HALO = "ZONE_HALO"
    MEMORY_BUDGET = "MEMORY_BUDGET"


class ViewParameters(ViewParameterNames):
    """Declares the camera and view parameters on an algorithm and reads them back.

    ``ViewParameters(alg).declare()`` in ``initAlgorithm``; ``ViewParameters(alg).read(...)``
    in ``processAlgorithm``.  The parameters are generated from the ``camera``, ``view`` (or
    ``scoring``) and ``parallel`` groups of :mod:`core.options` (:mod:`.options`).
    """

    def __init__(self, alg: QgsProcessingAlgorithm) -> None:
        self.alg = alg

    # -----------------------------------------------------------------------------------------
    def declare(self, scoring: bool = False) -> None:
        """Add the camera and view parameters to the algorithm (advanced ones flagged);
        ``scoring``: only those that score given views (camera, GSD/DISTANCE, TH, DMAX, SEED,
        the evaluation points), for ``ovp:evaluate``."""
        popt.declare_group(self.alg, "camera", camera={"choices": CAMERA_CHOICES})
        popt.declare_group(self.alg, "scoring" if scoring else "view")
        if not scoring:
            popt.declare_group(self.alg, "parallel")

    # -----------------------------------------------------------------------------------------
    def values(self, parameters, context, groups=("view", "parallel")) -> dict:
        """The camera's and ``groups``' option values (:func:`.options.values`), with the CAMERA
        choice: a preset, or ``None`` with the custom camera's numbers (CAMERA=Custom)."""
        alg = self.alg
        v = popt.values(alg, parameters, context, "camera", ("focal_mm", "sensor_mm", "image_px", "pitch_range"))
        for g in groups:
            v.update(popt.values(alg, parameters, context, g))
        name = alg.parameterAsEnumString(parameters, self.CAMERA, context) or self._drone_camera(parameters, context)
        if name == CUSTOM_CAMERA:
            missing = [k for k in ("focal_mm", "sensor_mm", "image_px") if v.get(k) is None]
            if missing:
                raise InputError(f"CAMERA={CUSTOM_CAMERA} needs {{{missing[0]}}}", param=missing[0])
            v["camera"] = None
        else:
            # a preset: the custom camera's parameters (advanced, with the P1's numbers) unused
            v.update(camera=name, focal_mm=None, sensor_mm=None, image_px=None, pitch_range=None)
        return v

    def _drone_camera(self, parameters, context) -> str:
        """The camera of an empty CAMERA: the DRONE's own (M3E, M4E, ...), else the P1, as
        ``ovp plan`` (:func:`~..core.drones.default_camera`); the P1 where there is no DRONE."""
        from ..core.drones import default_camera

        if self.alg.parameterDefinition("DRONE") is None:
            return DEFAULT_CAMERA
        drone = self.alg.parameterAsEnumString(parameters, "DRONE", context)
        return default_camera(drone) if drone else DEFAULT_CAMERA

    def engine(self, parameters, context):
        """The core ``EngineOptions`` (where the zones are planned), checked before planning."""
        from ..core.request import build  # the pipeline loads when an algorithm runs, not with QGIS

        return build(popt.values(self.alg, parameters, context, "parallel"), ("parallel",)).engine

    def read_scoring(self, parameters, context):
        """The core ``ViewPlanOptions`` of :meth:`declare` ``(scoring=True)``'s parameters
        (the planning ones at their defaults: they do not score)."""
        from ..core.request import build  # the pipeline loads when an algorithm runs, not with QGIS

        return build(self.values(parameters, context, ("scoring",)), ("camera", "scoring")).views

    def read(self, parameters, context):
        """The core ``ViewPlanOptions``, checked before any site is built; ``FOCUS`` (the focus
        areas, with their ``t_h``/``gsd_m`` fields) read as the core's ``Footprints``."""
        from ..core.request import build  # the pipeline loads when an algorithm runs, not with QGIS
        from . import qgis_io

        values = self.values(parameters, context)
        if self.alg.parameterDefinition(self.FOCUS) is not None:
            source = self.alg.parameterAsSource(parameters, self.FOCUS, context)
            if source is not None:
                values["focus"] = qgis_io.footprints_from_source(source, self.FOCUS)
        return build(values, ("camera", "view", "parallel")).views
