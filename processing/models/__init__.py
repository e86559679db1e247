"""The Graphical Modeler models shipped with the plugin (``*.model3`` in this folder).

The provider adds each one as an algorithm of its own (``ovp:<model name>``), so they appear in
the toolbox and in ``qgis_process list`` next to the ``ovp:`` algorithms they chain.
"""

from __future__ import annotations

import os

from qgis.core import (
    QgsApplication,
    QgsMessageLog,
    QgsProcessingModelAlgorithm,
    QgsProcessingParameterDefinition,
)
from qgis.PyQt import sip
from qgis.PyQt.QtCore import QCoreApplication

from ..compat import LOG_WARNING

__all__ = ["MODELS_DIR", "OvpModel", "load_models"]

MODELS_DIR = os.path.dirname(os.path.abspath(__file__))
LOG_TAG = "OVP Planner"


def _optional_outputs(model: QgsProcessingModelAlgorithm) -> None:
    """Make the model's outputs that have a default optional.

    A model output's parameter copies the step's own, required, so ``qgis_process`` would
    refuse a run that leaves one out though its default is a temporary layer.
    """
    for definition in model.destinationParameterDefinitions():
        if definition.defaultValue() is not None:
            definition.setFlags(definition.flags() | QgsProcessingParameterDefinition.FlagOptional)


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

    # QGIS 3.22 stops a model run at an output given no value, though the output is optional
    # with a default (temporary); the toolbox's dialog and qgis_process fill them in,
    # processing.run does not.
    def _with_default_outputs(self, parameters) -> dict:
        filled = dict(parameters)
        for definition in self.destinationParameterDefinitions():
            if filled.get(definition.name()) is None and definition.defaultValue() is not None:
                filled[definition.name()] = definition.defaultValue()
        return filled

    def processAlgorithm(self, parameters, context, feedback):  # noqa: N802 (QGIS's name)
        return QgsProcessingModelAlgorithm.processAlgorithm(
            self, self._with_default_outputs(parameters), context, feedback
        )

    def createInstance(self):  # noqa: N802 (QGIS's name)
        # the C++ createInstance would make a plain model (its id then the display name)
        model = OvpModel(self._algorithm_name)
        model.loadVariant(self.toVariant())
        model.setSourceFilePath(self.sourceFilePath())
        _optional_outputs(model)
        return model


def load_models(folder: str = MODELS_DIR, provider_id: str = "ovp") -> list[QgsProcessingModelAlgorithm]:
    """Every ``.model3`` of ``folder`` (sorted by file name) as a model algorithm.

    ``provider_id``: the provider that will own them and whose algorithms they chain.  A file
    that does not load (unreadable, broken XML, or a model without a name, which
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
        _optional_outputs(model)
        models.append(model)
    registry = QgsApplication.processingRegistry()
    if models and registry.providerById(provider_id) is None:
        _reload_when_registered(models, provider_id)
    return models


def _reload_when_registered(models: list, provider_id: str) -> None:
    """Load ``models`` again once the provider ``provider_id`` is in the registry.

    A provider's ``loadAlgorithms`` runs before the registry knows it, so a model read there
    cannot find its ``ovp:`` steps: it has no outputs (``qgis_process help`` lists none, and an
    instance made from it has none either).  Read again from its own definition once the
    provider is registered, it finds them.
    """
    registry = QgsApplication.processingRegistry()

    def added(added_id: str) -> None:
        if added_id != provider_id:
            return
        registry.providerAdded.disconnect(added)
        for model in models:
            if not sip.isdeleted(model):
                path = model.sourceFilePath()
                model.loadVariant(model.toVariant())
                model.setSourceFilePath(path)
                _optional_outputs(model)

    registry.providerAdded.connect(added)
