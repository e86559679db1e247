"""Build the Graphical Modeler model ``processing/models/ovp_pipeline.model3`` with QGIS's API.

    QT_QPA_PLATFORM=offscreen .venv/bin/python tools/make_model.py [OUTPUT.model3]

The model chains the ``ovp:`` algorithms as a user would in the modeler: Rough model and
safe-flying zone -> Plan optimised views -> Zones and sub-zones -> Plan trajectories for views
-> Export missions.  Its inputs are the site (footprints with a height field, or a DSM and
DTM, safety margin and minimum height above ground), the camera, GSD and overlap, the drones
(how many, which) and the mission formats; its outputs the layers of each step and the mission
folder.  The model parameters are clones of the child algorithms' own definitions (same names,
types, defaults and ranges), so the model cannot drift from them: run this script again when an
algorithm changes, and commit the ``.model3``.

The file is written by QGIS itself (``QgsProcessingModelAlgorithm.toFile``); built with QGIS
3.22 it loads in 3.22 and every later version.
"""

from __future__ import annotations

import os
import sys
from dataclasses import replace

#: the model's name in the file: the toolbox shows it; the algorithm id is the file's stem
MODEL_NAME = "Plan a site (model)"
MODEL_GROUP = "OVP Planner"
DEFAULT_OUTPUT = os.path.join(
    os.path.dirname(os.path.abspath(__file__)), os.pardir, "processing", "models", "ovp_pipeline.model3"
)

#: the model's inputs: (model parameter, child algorithm whose definition it clones)
INPUTS = (
    ("INPUT", "ovp:roughmodel"),
    ("HEIGHT_FIELD", "ovp:roughmodel"),
    ("DEFAULT_HEIGHT", "ovp:roughmodel"),
    ("DSM", "ovp:roughmodel"),
    ("DTM", "ovp:roughmodel"),
    ("MARGIN", "ovp:roughmodel"),
    ("MIN_AGL", "ovp:roughmodel"),
    ("CAMERA", "ovp:exportmissions"),  # the presets (no Custom: the model has no sensor inputs)
    ("GSD", "ovp:planviews"),
    ("OVERLAP", "ovp:planviews"),
    ("DRONES", "ovp:zones"),
    ("DRONE", "ovp:zones"),
    ("FORMATS", "ovp:exportmissions"),
    ("FIRMWARE", "ovp:exportmissions"),
    ("HEIGHT_REF", "ovp:exportmissions"),
)
#: the site parameters every site-building step takes
SITE = ("INPUT", "HEIGHT_FIELD", "DEFAULT_HEIGHT", "DSM", "DTM", "MARGIN", "MIN_AGL")

#: (child id, algorithm, model inputs it takes, {parameter: (child id, child output)},
#:  {model output: child output}, description), in chain order
CHAIN = (
    ("roughmodel", "ovp:roughmodel", SITE, {},
     {"BUILDINGS": "BUILDINGS", "SAFE_ZONE": "SAFE_ZONE"}, "Rough model and safe-flying zone"),
    ("planviews", "ovp:planviews", (*SITE, "CAMERA", "GSD", "OVERLAP"), {},
     {"VIEWS": "VIEWS"}, "Plan optimised views"),
    ("zones", "ovp:zones", (*SITE, "DRONES", "DRONE"), {"VIEWS": ("planviews", "VIEWS")},
     {"ZONES": "ZONES_OUT", "SUBZONES": "SUBZONES"}, "Zones and sub-zones for drones"),
    ("trajectories", "ovp:trajectories", (*SITE, "DRONES", "DRONE"),
     {"VIEWS": ("zones", "VIEWS_OUT"), "ZONES": ("zones", "ZONES_OUT")},
     {"FLIGHTS": "FLIGHTS", "WAYPOINTS": "WAYPOINTS"}, "Plan trajectories for views"),
    ("exportmissions", "ovp:exportmissions", ("DRONE", "CAMERA", "FORMATS", "FIRMWARE", "HEIGHT_REF"),
     {"WAYPOINTS": ("trajectories", "WAYPOINTS")}, {"MISSIONS": "MISSIONS"}, "Export missions"),
)

HELP = {
    "ALG_DESC": (
        "The OVP pipeline as a Graphical Modeler model, one step after the other: the rough model "
        "and safe-flying zone of the site, the optimised views, one zone per drone with its "
        "sub-zones, the flights per battery, and the mission files. Open it in the modeler "
        "(Edit model) to change a step or expose more of its parameters; Plan flights and "
        "export missions does the same in one algorithm."
    ),
    "INPUT": "Building footprints with a height field (or give a DSM and DTM).",
    "CAMERA": "The camera preset: it sets the viewing distance for the GSD and is the DJI WPML payload.",
    "GSD": "Ground sampling distance in m per pixel; it sets the viewing distance.",
    "DRONES": "Number of drones: one zone each.",
    "exportmissions:MISSIONS": "The mission folder: zone_<k>/z<k>_f<j>.<ext> per flight and format.",
    "ALG_CREATOR": "OVP Planner",
}


def build_model():
    """The model, built from the registered ``ovp:`` algorithms (the plugin must be loaded)."""
    from ovp_planner.core.options import option
    from ovp_planner.processing.options import help_text
    from qgis.core import (
        QgsApplication,
        QgsProcessingModelAlgorithm,
        QgsProcessingModelChildAlgorithm,
        QgsProcessingModelChildDependency,
        QgsProcessingModelChildParameterSource,
        QgsProcessingModelOutput,
        QgsProcessingModelParameter,
        QgsProcessingParameterDefinition,
    )
    from qgis.PyQt.QtCore import QPointF

    registry = QgsApplication.processingRegistry()
    model = QgsProcessingModelAlgorithm(MODEL_NAME, MODEL_GROUP)
    for k, (name, alg_id) in enumerate(INPUTS):
        alg = registry.algorithmById(alg_id)
        if alg is None:
            raise RuntimeError(f"{alg_id} is not registered: load the plugin first")
        definition = alg.parameterDefinition(name).clone()
        if name == "CAMERA":
            # one CAMERA for the views (planviews has no DRONE) and the payload: the P1 unless chosen
            definition.setDefaultValue("P1")
            definition.setFlags(definition.flags() & ~QgsProcessingParameterDefinition.FlagOptional)
            definition.setHelp(help_text(replace(option("camera"), default_text="P1")))
        component = QgsProcessingModelParameter(name)
        component.setPosition(QPointF(120.0 + 190.0 * (k % 5), 60.0 + 60.0 * (k // 5)))
        model.addModelParameter(definition, component)

    previous = None
    for k, (child_id, alg_id, inputs, links, outputs, description) in enumerate(CHAIN):
        child = QgsProcessingModelChildAlgorithm(alg_id)
        if child.algorithm() is None:
            raise RuntimeError(f"{alg_id} is not registered: load the plugin first")
        child.setChildId(child_id)
        child.setDescription(description)
        child.setPosition(QPointF(220.0 + 260.0 * k, 320.0 + 40.0 * (k % 2)))
        for name in inputs:
            child.addParameterSources(name, [QgsProcessingModelChildParameterSource.fromModelParameter(name)])
        for name, (source_id, output) in links.items():
            child.addParameterSources(name, [QgsProcessingModelChildParameterSource.fromChildOutput(source_id, output)])
        for definition in child.algorithm().parameterDefinitions():
            # a required parameter that the model does not expose takes the algorithm's default,
            # as the modeler's dialog fills it in; optional ones stay unset (the algorithm's own)
            if (
                definition.name() in inputs
                or definition.name() in links
                or definition.isDestination()
                or definition.flags() & QgsProcessingParameterDefinition.FlagOptional
            ):
                continue
            if definition.defaultValue() is None:
                raise RuntimeError(f"{alg_id}: {definition.name()} is required and has no default")
            child.addParameterSources(
                definition.name(), [QgsProcessingModelChildParameterSource.fromStaticValue(definition.defaultValue())]
            )
        if previous is not None and not links:
            # planviews does not read the rough model's layers (it builds the site again), but
            # a user reads the chain in this order and a bad site fails at its first step
            child.setDependencies([QgsProcessingModelChildDependency(previous)])
        model_outputs = {}
        for out_name, child_output in outputs.items():
            out = QgsProcessingModelOutput(out_name, child.algorithm().parameterDefinition(child_output).description())
            out.setChildId(child_id)
            out.setChildOutputName(child_output)
            # not given: a temporary layer (folder), so that a run needs no destination at all
            out.setDefaultValue("TEMPORARY_OUTPUT")
            out.setMandatory(False)
            out.setPosition(QPointF(220.0 + 260.0 * k, 460.0 + 40.0 * len(model_outputs)))
            model_outputs[out_name] = out
        child.setModelOutputs(model_outputs)
        model.addChildAlgorithm(child)
        previous = child_id
    model.updateDestinationParameters()
    model.setHelpContent(HELP)
    return model


def main(argv: list[str]) -> int:
    os.environ.setdefault("QT_QPA_PLATFORM", "offscreen")
    # Qt writes XML attributes in hash order: a fixed seed gives the same file for the same model
    if os.environ.get("QT_HASH_SEED") != "0":
        os.environ["QT_HASH_SEED"] = "0"
        os.execv(sys.executable, [sys.executable, *argv])
    from qgis.core import QgsApplication

    app = QgsApplication([], False)
    app.initQgis()
    try:
        # QGIS's native algorithms without its Processing plugin: no sys.path change needed
        from qgis.analysis import QgsNativeAlgorithms

        QgsApplication.processingRegistry().addProvider(QgsNativeAlgorithms())
        import ovp_planner

        plugin = ovp_planner.classFactory(None)
        plugin.initProcessing()
        model = build_model()
        path = os.path.normpath(argv[1] if len(argv) > 1 else DEFAULT_OUTPUT)
        errors = model.validate()[1] if hasattr(model, "validate") else []
        if errors:
            print("\n".join(errors), file=sys.stderr)
            return 1
        if not model.toFile(path):
            print(f"cannot write {path}", file=sys.stderr)
            return 1
        print(f"{path}: {len(model.childAlgorithms())} steps, {len(model.parameterDefinitions())} parameters")
        plugin.unload()
        return 0
    finally:
        app.exitQgis()


if __name__ == "__main__":
    sys.exit(main(sys.argv))
