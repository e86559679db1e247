"""The camera and view-planning parameters shared by every algorithm that plans views
(``ovp:planviews``, ``ovp:planflights``): one declaration and one reader, so they cannot drift.

The parameters (``CAMERA`` ... ``IMAGE_H_PX``) become a core
:class:`~ovp_planner.core.planviews.ViewPlanOptions`, checked before any site is built.
"""

from __future__ import annotations

from qgis.core import (
    QgsProcessingAlgorithm,
    QgsProcessingParameterBoolean,
    QgsProcessingParameterEnum,
    QgsProcessingParameterNumber,
)
from qgis.PyQt.QtCore import QCoreApplication

from ..core.camera import CAMERAS
from ..core.errors import InputError
from .compat import NUMBER_DOUBLE, NUMBER_INTEGER, set_advanced

__all__ = [
    "ViewParameterNames",
    "ViewParameters",
    "CUSTOM_CAMERA",
    "CAMERA_CHOICES",
    "DEFAULT_CAMERA",
    "add_number",
    "optional_double",
    "views_layer",
]

#: the CAMERA choice that uses FOCAL_MM, SENSOR_W_MM, SENSOR_H_MM, IMAGE_W_PX, IMAGE_H_PX
CUSTOM_CAMERA = "Custom"
#: CAMERA values: the core's presets, then Custom (static strings: ``CAMERA=P1`` in qgis_process)
CAMERA_CHOICES = [*CAMERAS, CUSTOM_CAMERA]
DEFAULT_CAMERA = "P1"


def views_layer(model, views):
    """``core.planviews.views_layer`` with headings in [0, 360).

    The core rounds headings to 3 decimals, so one just below 360 becomes 360.0; that is 0.
    """
    from ..core.planviews import views_layer as core_views_layer

    layer = core_views_layer(model, views)
    layer.columns["heading_deg"] = [h % 360.0 for h in layer.columns["heading_deg"]]
    return layer


def add_number(alg, name, description, default, minimum, optional=False, integer=False):
    """Add a number parameter to ``alg``; returns its definition."""
    alg.addParameter(
        QgsProcessingParameterNumber(
            name,
            description,
            type=NUMBER_INTEGER if integer else NUMBER_DOUBLE,
            defaultValue=default,
            optional=optional,
            minValue=minimum,
        )
    )
    return alg.parameterDefinition(name)


def add_choice(alg, name, description, options, default) -> None:
    """Add a required single choice to ``alg`` whose value is the option string itself (so
    qgis_process takes ``NAME=M300``)."""
    alg.addParameter(
        QgsProcessingParameterEnum(name, description, options=options, defaultValue=default, usesStaticStrings=True)
    )


def optional_double(alg, parameters, name, context) -> float | None:
    """An optional number parameter: ``None`` when it is empty."""
    if not (alg.parameterAsString(parameters, name, context) or "").strip():
        return None
    return alg.parameterAsDouble(parameters, name, context)


class ViewParameterNames:
    """The camera and view parameter names as class constants (a mixin for the algorithms)."""

    CAMERA = "CAMERA"
    FOCAL_MM = "FOCAL_MM"
    SENSOR_W_MM = "SENSOR_W_MM"
    SENSOR_H_MM = "SENSOR_H_MM"
    IMAGE_W_PX = "IMAGE_W_PX"
    IMAGE_H_PX = "IMAGE_H_PX"
    GSD = "GSD"
    DISTANCE = "DISTANCE"
    OVERLAP = "OVERLAP"
    TH = "TH"
    DMAX = "DMAX"
    SEED = "SEED"
    VIEW_SPACING = "VIEW_SPACING"
    CONSTRAINT_SPACING = "CONSTRAINT_SPACING"
    EVALUATION_SPACING = "EVALUATION_SPACING"
    GROUND_MARGIN = "GROUND_MARGIN"
    MAX_AGL = "MAX_AGL"
    MEMORY_BUDGET = "MEMORY_BUDGET"
    WORKERS = "WORKERS"
    SUBSTITUTION = "SUBSTITUTION"
    OPTIMIZE_ROUNDS = "OPTIMIZE_ROUNDS"


class ViewParameters(ViewParameterNames):
    """Declares the camera and view parameters on an algorithm and reads them back.

    ``ViewParameters(alg).declare()`` in ``initAlgorithm``; ``ViewParameters(alg).read(...)``
    in ``processAlgorithm``.  Its strings are translated in the context ``ViewParameters``,
    shared by every algorithm.
    """

    def __init__(self, alg: QgsProcessingAlgorithm) -> None:
        self.alg = alg

    # The context is the class name, which is where pylupdate5 files ``self.tr()`` strings.
    def tr(self, string: str) -> str:
        return QCoreApplication.translate("ViewParameters", string)

    def _number(self, *args, **kwargs):
        return add_number(self.alg, *args, **kwargs)

    # -----------------------------------------------------------------------------------------
    def declare(self, scoring: bool = False) -> None:
        """Add the camera and view parameters to the algorithm (advanced ones flagged);
        ``scoring``: only those that score given views (camera, GSD/DISTANCE, TH, DMAX, SEED,
        the evaluation points), for ``ovp:evaluate``."""
        alg = self.alg
        add_choice(alg, self.CAMERA, self.tr("Camera"), CAMERA_CHOICES, DEFAULT_CAMERA)
        self._number(self.GSD, self.tr("Ground sampling distance (m per pixel)"), 0.01, 0.0)
        self._number(
            self.DISTANCE, self.tr("Viewing distance (m; overrides the GSD)"), None, 0.0, optional=True
        )
        if not scoring:
            self._number(self.OVERLAP, self.tr("Image overlap (between 0 and 1)"), 0.85, 0.0)
        self._number(self.TH, self.tr("Reconstructability threshold TH"), 3.0, 0.0)
        self._number(
            self.DMAX, self.tr("Farthest distance that counts (m; empty: twice the viewing distance)"),
            None, 0.0, optional=True,
        )
        self._number(self.SEED, self.tr("Random seed"), 0, 0, integer=True)
        if scoring:
            advanced = [
                self._number(self.EVALUATION_SPACING, self.tr("Evaluation point spacing (m)"), 1.5, 0.1),
                self._number(
                    self.GROUND_MARGIN, self.tr("Ground sampled around the buildings (m)"), 20.0, 0.0
                ),
            ]
            advanced += self._custom_camera()
            for param in advanced:
                set_advanced(param)
            return
        advanced = [
            self._number(
                self.VIEW_SPACING, self.tr("Initial view spacing (fraction of the disk size)"), 0.5, 0.01
            ),
            self._number(self.CONSTRAINT_SPACING, self.tr("Constraint point spacing (m)"), 2.0, 0.1),
            self._number(self.EVALUATION_SPACING, self.tr("Evaluation point spacing (m)"), 1.5, 0.1),
            self._number(
                self.GROUND_MARGIN, self.tr("Ground sampled around the buildings (m)"), 20.0, 0.0
            ),
            self._number(self.MAX_AGL, self.tr("Highest view above the ground (m)"), 200.0, 0.0),
            self._number(
                self.MEMORY_BUDGET, self.tr("Memory budget of the run (GB; empty: 60 % of the RAM)"),
                None, 0.01, optional=True,
            ),
            self._number(
                self.WORKERS,
                self.tr("Dask worker processes for the zones (empty: automatic; 0: in this process)"),
                None, 0, optional=True, integer=True,
            ),
        ]
        alg.addParameter(
            QgsProcessingParameterBoolean(
                self.SUBSTITUTION, self.tr("Substitute better neighbouring views (step 2)"),
                defaultValue=True,
            )
        )
        advanced.append(alg.parameterDefinition(self.SUBSTITUTION))
        advanced.append(self._number(
            self.OPTIMIZE_ROUNDS,
            self.tr("Rounds of step 1 again after step 2, then step 2 (0: one pass)"), 2, 0, integer=True,
        ))
        advanced += self._custom_camera()
        for param in advanced:
            set_advanced(param)

    def _custom_camera(self) -> list:
        p1 = CAMERAS[DEFAULT_CAMERA]
        return [
            self._number(self.FOCAL_MM, self.tr("Custom camera: focal length (mm)"), p1.focal_mm, 0.0),
            self._number(
                self.SENSOR_W_MM, self.tr("Custom camera: sensor width (mm)"), p1.sensor_w_mm, 0.0
            ),
            self._number(
                self.SENSOR_H_MM, self.tr("Custom camera: sensor height (mm)"), p1.sensor_h_mm, 0.0
            ),
            self._number(
                self.IMAGE_W_PX, self.tr("Custom camera: image width (pixels)"), p1.image_w_px, 1,
                integer=True,
            ),
            self._number(
                self.IMAGE_H_PX, self.tr("Custom camera: image height (pixels)"), p1.image_h_px, 1,
                integer=True,
            ),
        ]

    # -----------------------------------------------------------------------------------------
    def camera(self, parameters, context):
        """The core ``Camera``: a preset, or Custom from the advanced parameters."""
        from ..core.camera import Camera, camera_preset

        alg = self.alg
        name = alg.parameterAsEnumString(parameters, self.CAMERA, context) or DEFAULT_CAMERA
        if name != CUSTOM_CAMERA:
            return camera_preset(name)
        return Camera.custom(
            alg.parameterAsDouble(parameters, self.FOCAL_MM, context),
            sensor_mm=(
                alg.parameterAsDouble(parameters, self.SENSOR_W_MM, context),
                alg.parameterAsDouble(parameters, self.SENSOR_H_MM, context),
            ),
            image_px=(
                alg.parameterAsInt(parameters, self.IMAGE_W_PX, context),
                alg.parameterAsInt(parameters, self.IMAGE_H_PX, context),
            ),
        )

    def engine(self, parameters, context):
        """The core ``EngineOptions`` (where the zones are planned), checked before planning."""
        from ..core.parallel import EngineOptions

        text = (self.alg.parameterAsString(parameters, self.WORKERS, context) or "").strip()
        workers = self.alg.parameterAsInt(parameters, self.WORKERS, context) if text else None
        options = EngineOptions(workers=workers)
        options.check()
        return options

    def _scoring_values(self, parameters, context) -> dict:
        """The ``ViewPlanOptions`` keywords that score views: camera, GSD/DISTANCE, TH, DMAX,
        SEED and the evaluation points (shared by :meth:`read` and :meth:`read_scoring`)."""
        alg = self.alg
        distance = optional_double(alg, parameters, self.DISTANCE, context)
        return dict(
            camera=self.camera(parameters, context),
            gsd=None if distance is not None else alg.parameterAsDouble(parameters, self.GSD, context),
            distance=distance,
            t_h=alg.parameterAsDouble(parameters, self.TH, context),
            d_max=optional_double(alg, parameters, self.DMAX, context),
            seed=alg.parameterAsInt(parameters, self.SEED, context),
            evaluation_spacing=alg.parameterAsDouble(parameters, self.EVALUATION_SPACING, context),
            ground_margin=alg.parameterAsDouble(parameters, self.GROUND_MARGIN, context),
        )

    def read_scoring(self, parameters, context):
        """The core ``ViewPlanOptions`` of :meth:`declare` ``(scoring=True)``'s parameters
        (the planning ones at their defaults: they do not score)."""
        from ..core.planviews import ViewPlanOptions

        options = ViewPlanOptions(**self._scoring_values(parameters, context))
        options.resolved_distance()
        if not options.t_h > 0:
            raise InputError(f"{self.TH}: the reconstructability threshold must be > 0, got {options.t_h:g}")
        return options

    def read(self, parameters, context):
        """The core ``ViewPlanOptions``, checked before any site is built."""
        from ..core.optimize import OptimizeOptions
        from ..core.planviews import ViewPlanOptions
        from ..core.reconstructability import ReconParams
        from ..core.viewpoints import ViewOptions

        alg = self.alg
        options = ViewPlanOptions(
            **self._scoring_values(parameters, context),
            overlap=alg.parameterAsDouble(parameters, self.OVERLAP, context),
            spacing_factor=alg.parameterAsDouble(parameters, self.VIEW_SPACING, context),
            constraint_spacing=alg.parameterAsDouble(parameters, self.CONSTRAINT_SPACING, context),
            max_memory_gb=optional_double(alg, parameters, self.MEMORY_BUDGET, context),
            views=ViewOptions(max_agl=alg.parameterAsDouble(parameters, self.MAX_AGL, context)),
            optimize=OptimizeOptions(
                substitute=alg.parameterAsBoolean(parameters, self.SUBSTITUTION, context),
                rounds=alg.parameterAsInt(parameters, self.OPTIMIZE_ROUNDS, context),
            ),
        )
        # The core checks these again; here they fail fast and name the parameter.
        d = options.resolved_distance()
        for name, check in (
            (self.OVERLAP, lambda: options.camera.disk_size(d, options.overlap)),
            (self.TH, lambda: ReconParams(d_max=1.0, t_h=options.t_h)),
        ):
            try:
                check()
            except InputError as exc:
                raise InputError(f"{name}: {exc}") from None
        return options
