"""The OVP Processing provider: toolbox, modeler and ``qgis_process`` (``ovp:...``)."""

from __future__ import annotations

import importlib
import os

from qgis.core import QgsMessageLog, QgsProcessingProvider
from qgis.PyQt.QtCore import QCoreApplication
from qgis.PyQt.QtGui import QIcon

from .compat import LOG_WARNING
from .native import binding_problems, preload_bundled_wheels

__all__ = ["OvpProvider", "REQUIRED_PACKAGES", "missing_packages"]

#: (import name, minimum major version) of what the core needs in QGIS's Python.  Some are
#: imported lazily by the core, so they are checked here rather than left to fail mid-run.
REQUIRED_PACKAGES: list[tuple[str, int]] = [
    ("numpy", 1),
    ("shapely", 2),
    ("pyproj", 3),
    ("scipy", 1),
    ("trimesh", 4),
    ("pymavlink", 2),
]

LOG_TAG = "OVP Planner"

_ICON = os.path.join(os.path.dirname(__file__), os.pardir, "ovp_plugin", "icons", "ovp.svg")


def _major(version: str) -> int:
    try:
        return int(str(version).split(".")[0])
    except ValueError:
        return 0


def missing_packages() -> list[str]:
    """Required packages that cannot be imported, are too old or are mis-bound, one line each.

    Imports shapely/pyproj wheels so that they keep their bundled GEOS/PROJ inside QGIS
    executables first (:mod:`.native`).
    """
    preload_bundled_wheels()
    missing = []
    for name, major in REQUIRED_PACKAGES:
        try:
            mod = importlib.import_module(name)
        except ImportError:
            missing.append(name if major <= 1 else f"{name}>={major}")
            continue
        if _major(getattr(mod, "__version__", "0")) < major:
            missing.append(f"{name}>={major} (found {mod.__version__})")
    if not missing:
        missing.extend(binding_problems())
    return missing


class OvpProvider(QgsProcessingProvider):
    """Provider ``ovp``; loads no algorithms (and logs why) when a dependency is missing."""

    def tr(self, string: str) -> str:
        return QCoreApplication.translate("OvpProvider", string)

    def id(self) -> str:
        return "ovp"

    def name(self) -> str:
        return "OVP Planner"

    def longName(self) -> str:
        return self.tr("OVP Planner: optimized views photogrammetry flight planning")

    def icon(self):
        return QIcon(os.path.normpath(_ICON))

    def loadAlgorithms(self) -> None:
        missing = missing_packages()
        if not missing:
            try:
                from .algorithms.compare import CompareAlgorithm
                from .algorithms.evaluate import EvaluateAlgorithm
                from .algorithms.exportmissions import ExportMissionsAlgorithm
                from .algorithms.fullpipeline import FullPipelineAlgorithm
                from .algorithms.planflights import PlanFlightsAlgorithm
                from .algorithms.planviews import PlanViewsAlgorithm
                from .algorithms.roughmodel import RoughModelAlgorithm
                from .algorithms.trajectories import TrajectoriesAlgorithm
                from .algorithms.zones import ZonesAlgorithm
            except ImportError as exc:
                missing = [getattr(exc, "name", None) or str(exc)]
        if missing:
            QgsMessageLog.logMessage(
                self.tr(
                    "OVP Planner algorithms are not available: missing or unusable Python "
                    "package(s) in QGIS's Python: {0}. Install them (pip) and restart QGIS."
                ).format("; ".join(missing)),
                LOG_TAG,
                LOG_WARNING,
            )
            return
        self.addAlgorithm(RoughModelAlgorithm())
        self.addAlgorithm(PlanViewsAlgorithm())
        self.addAlgorithm(PlanFlightsAlgorithm())
        self.addAlgorithm(ZonesAlgorithm())
        self.addAlgorithm(TrajectoriesAlgorithm())
        self.addAlgorithm(ExportMissionsAlgorithm())
        self.addAlgorithm(FullPipelineAlgorithm())
        self.addAlgorithm(EvaluateAlgorithm())
        self.addAlgorithm(CompareAlgorithm())
        # the shipped Graphical Modeler models (processing/models/*.model3), as ovp:<name>
        from .models import load_models

        for model in load_models():
            self.addAlgorithm(model)
