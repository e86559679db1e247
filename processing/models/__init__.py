"""The Graphical Modeler models shipped with the plugin (``*.model3`` in this folder).

The provider adds each one as an algorithm of its own (``ovp:<model name>``), so they appear in
the toolbox and in ``qgis_process list`` next to the ``ovp:`` algorithms they chain.
"""

from __future__ import annotations

import os

from qgis.core import QgsMessageLog, QgsProcessingModelAlgorithm
from qgis.PyQt.QtCore import QCoreApplication

from ..compat import LOG_WARNING

__all__ = ["MODELS_DIR", "OvpModel", "load_models"]

MODELS_DIR = os.path.dirname(os.path.abspath(__file__))
LOG_TAG = "OVP Planner"


class OvpModel(QgsProcessingModelAlgorithm):
    """A shipped model whose algorithm name is its file's stem (``ovp:ovp_pipeline``), a fixed
    lowercase id as the other ``ovp:`` algorithms have, while the toolbox shows the model's own
    name (a model's name is otherwise both its id and its display name)."""

    def __init__(self, algorithm_name: str = "") -> None:
        super().__init__()
        self._algorithm_name = algorithm_name

    def name(self) -> str:
        return self._algorithm_name or QgsProcessingModelAlgorithm.name(self)

    def displayName(self) -> str:  # noqa: N802 (QGIS's name)
        return QgsProcessingModelAlgorithm.name(self)

    # QGIS 3.22 refuses a model run that gives an output no value, though the output has a
    # default (temporary); the toolbox's dialog fills them in, processing.run does not.
    def _with_default_outputs(self, parameters) -> dict:
        filled = dict(parameters)
        for definition in self.destinationParameterDefinitions():
            if filled.get(definition.name()) is None and definition.defaultValue() is not None:
                filled[definition.name()] = definition.defaultValue()
        return filled

    def checkParameterValues(self, parameters, context):  # noqa: N802 (QGIS's name)
        return QgsProcessingModelAlgorithm.checkParameterValues(
            self, self._with_default_outputs(parameters), context
        )

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802 (QGIS's name)
        return QgsProcessingModelAlgorithm.processAlgorithm(
            self, self._with_default_outputs(parameters), context, feedback
        )

    def createInstance(self):  # noqa: N802 (QGIS's name)
        # the C++ createInstance would make a plain model (its id then the display name)
        model = OvpModel(self._algorithm_name)
        model.loadVariant(self.toVariant())
        model.setSourceFilePath(self.sourceFilePath())
        return model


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
        model = OvpModel(os.path.splitext(name)[0].lower())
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
