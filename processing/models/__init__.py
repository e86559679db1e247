"""The Graphical Modeler models shipped with the plugin (``*.model3`` in this folder).

The provider adds each one as an algorithm of its own (``ovp:<model name>``), so they appear in
the toolbox and in ``qgis_process list`` next to the ``ovp:`` algorithms they chain.
"""

from __future__ import annotations

import os

from qgis.core import QgsMessageLog, QgsProcessingModelAlgorithm
from qgis.PyQt.QtCore import QCoreApplication

from ..compat import LOG_WARNING

__all__ = ["MODELS_DIR", "load_models"]

MODELS_DIR = os.path.dirname(os.path.abspath(__file__))
LOG_TAG = "OVP Planner"


def load_models(folder: str = MODELS_DIR) -> list[QgsProcessingModelAlgorithm]:
    """Every ``.model3`` of ``folder`` (sorted by file name) as a model algorithm.

    A file that does not load (unreadable, broken XML, or a model without a name, which
    cannot get an algorithm id) is skipped, and the message log says which.
    """
    models = []
    try:
        names = sorted(n for n in os.listdir(folder) if n.lower().endswith(".model3"))
    except OSError:
        return models
    for name in names:
        path = os.path.join(folder, name)
        model = QgsProcessingModelAlgorithm()
        if not model.fromFile(path) or not model.name():
            QgsMessageLog.logMessage(
                QCoreApplication.translate("OvpProvider", "The model {0} cannot be loaded; it is skipped.").format(path),
                LOG_TAG,
                LOG_WARNING,
            )
            continue
        # the file's path, so that the toolbox's "Edit model" opens and saves this file
        model.setSourceFilePath(path)
        models.append(model)
    return models
