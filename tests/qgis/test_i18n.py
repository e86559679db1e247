"""Translations: the .ts matches the sources' tr() contexts, and the compiled .qm applies."""

from __future__ import annotations

import os
import re
import shutil
import subprocess
import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

try:
    from qgis.core import QgsApplication, QgsSettings
    from qgis.PyQt.QtCore import QCoreApplication
except ImportError:
    if os.environ.get("OVP_REQUIRE_QGIS") == "1":
        raise
    pytest.skip("qgis is not importable (OVP_REQUIRE_QGIS=1 makes this an error)", allow_module_level=True)

pytestmark = pytest.mark.qgis


def _root() -> Path:
    import ovp_planner

    return Path(ovp_planner.__file__).resolve().parent


I18N = _root() / "i18n"
TS = I18N / "ovp_planner_zh_CN.ts"
CJK = re.compile(r"[\u4e00-\u9fff]")


def _messages(path: Path) -> dict[tuple[str, str], ET.Element]:
    root = ET.parse(path).getroot()
    out = {}
    for ctx in root.iter("context"):
        name = ctx.findtext("name")
        for msg in ctx.iter("message"):
            out[(name, msg.findtext("source"))] = msg.find("translation")
    return out


def _have(tool: str) -> str | None:
    return shutil.which(tool) or (f"/usr/lib/qt5/bin/{tool}" if os.path.exists(f"/usr/lib/qt5/bin/{tool}") else None)


@pytest.fixture(scope="module")
def qm_dir(tmp_path_factory) -> Path:
    if not _have("lrelease"):
        pytest.skip("lrelease (qttools5-dev-tools) is not installed")
    out = tmp_path_factory.mktemp("qm")
    res = subprocess.run([str(I18N / "build.sh"), str(out)], capture_output=True, text=True, timeout=120)
    assert res.returncode == 0, res.stderr
    assert (out / "ovp_planner_zh_CN.qm").stat().st_size > 0
    assert res.stdout.strip().endswith("ovp_planner_zh_CN.qm")
    return out


def test_ts_is_complete():
    msgs = _messages(TS)
    assert len(msgs) >= 30
    contexts = {ctx for ctx, _ in msgs}
    # OvpOptions: the labels and help of every option (core/options.py, one declaration for
    # the CLI and Processing); SiteParameters: the site parameters' messages (site_params.py);
    # DependencyMessage, PlanSiteDialog: the plugin's dependency bar and dialog (ovp_plugin/)
    assert contexts == {
        "OvpPlugin", "OvpProvider", "OvpOptions", "OvpAlgorithm", "DependencyMessage", "PlanSiteDialog",
        "SiteParameters", "RoughModelAlgorithm",
        "PlanViewsAlgorithm", "PlanFlightsAlgorithm", "FlightParameters", "MissionParameters",
        "ZonesAlgorithm", "TrajectoriesAlgorithm", "ExportMissionsAlgorithm", "FullPipelineAlgorithm",
        "EvaluateAlgorithm", "CompareAlgorithm", "BaselineAlgorithm",
    }
    for (ctx, src), tr in msgs.items():
        assert tr is not None and (tr.text or "").strip(), f"{ctx}: {src!r} has no translation"
        assert tr.get("type") not in ("unfinished", "obsolete", "vanished"), (ctx, src)
        assert CJK.search(tr.text), f"{ctx}: {src!r} is not translated into Chinese"
        placeholders = sorted(re.findall(r"\{\d\}", src))
        assert placeholders == sorted(re.findall(r"\{\d\}", tr.text)), f"placeholders differ: {src!r}"


def test_ts_matches_the_sources(tmp_path):
    """pylupdate5 on the sources finds exactly the (context, source) pairs of the .ts."""
    tool = _have("pylupdate5")
    if not tool:
        pytest.skip("pylupdate5 (pyqt5-dev-tools) is not installed")
    pro = (I18N / "ovp_planner.pro").read_text(encoding="utf-8")
    sources = re.findall(r"\.\./[\w/]+\.py", pro)
    assert sources, "no SOURCES in ovp_planner.pro"
    fresh = tmp_path / "fresh.ts"
    (tmp_path / "fresh.pro").write_text(
        "SOURCES = " + " ".join(str((I18N / s).resolve()) for s in sources) + f"\nTRANSLATIONS = {fresh}\n",
        encoding="utf-8",
    )
    res = subprocess.run([tool, "-noobsolete", str(tmp_path / "fresh.pro")], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    assert set(_messages(fresh)) == set(_messages(TS)), "i18n/update.sh has not been run after a change"
    # every module with self.tr() strings is listed in the .pro
    listed = {Path(s).name for s in sources}
    for path in list((_root() / "processing").rglob("*.py")) + list((_root() / "ovp_plugin").rglob("*.py")):
        if "self.tr(" in path.read_text(encoding="utf-8"):
            assert path.name in listed, f"{path} has tr() strings but is not in ovp_planner.pro"


def test_locale_candidates():
    from ovp_planner.ovp_plugin.translation import locale_candidates

    assert locale_candidates("zh-Hans") == ["zh_Hans", "zh_CN", "zh"]  # QGIS's own name
    assert locale_candidates("zh_CN") == ["zh_CN", "zh"]
    assert locale_candidates("de") == ["de"]
    assert locale_candidates("C") == [] and locale_candidates("") == []


def test_qm_translates_plugin_provider_and_algorithm(qgis_processing, qm_dir):
    from ovp_planner.ovp_plugin.translation import install_translator, remove_translator
    from ovp_planner.processing.algorithms.planflights import PlanFlightsAlgorithm
    from ovp_planner.processing.algorithms.planviews import PlanViewsAlgorithm
    from ovp_planner.processing.algorithms.roughmodel import RoughModelAlgorithm
    from ovp_planner.processing.provider import OvpProvider

    english = RoughModelAlgorithm()
    english.initAlgorithm()
    translator = install_translator("zh_CN", str(qm_dir))
    assert translator is not None
    try:
        alg = RoughModelAlgorithm()
        alg.initAlgorithm()
        assert alg.displayName() == "粗略模型与安全飞行区"
        assert alg.group() == "场地"
        assert alg.name() == "roughmodel" and alg.groupId() == "site"  # never translated
        assert CJK.search(alg.shortHelpString()) and "height_m" in alg.shortHelpString()
        for p in alg.parameterDefinitions():
            assert CJK.search(p.description()), f"{p.name()}: {p.description()!r} is not translated"
        views = PlanViewsAlgorithm()
        views.initAlgorithm()
        assert views.displayName() == "规划优化视角"
        assert views.group() == "视角"
        assert views.name() == "planviews" and views.groupId() == "views"
        assert CJK.search(views.shortHelpString()) and "LEVEL_I_PERCENT" in views.shortHelpString()
        for p in views.parameterDefinitions():
            assert CJK.search(p.description()), f"{p.name()}: {p.description()!r} is not translated"
        for o in views.outputDefinitions():
            assert CJK.search(o.description()), f"{o.name()}: {o.description()!r} is not translated"
        # the shared site parameters read the same in both algorithms
        assert views.parameterDefinition("MARGIN").description() == alg.parameterDefinition("MARGIN").description()
        flights = PlanFlightsAlgorithm()
        flights.initAlgorithm()
        assert flights.displayName() == "按无人机规划航线"
        assert flights.group() == "航线"
        assert flights.name() == "planflights" and flights.groupId() == "flights"
        assert CJK.search(flights.shortHelpString()) and "FLIGHT_COUNT" in flights.shortHelpString()
        for p in flights.parameterDefinitions():
            assert CJK.search(p.description()), f"{p.name()}: {p.description()!r} is not translated"
        for o in flights.outputDefinitions():
            assert CJK.search(o.description()), f"{o.name()}: {o.description()!r} is not translated"
        # the shared view parameters read the same in both algorithms
        assert flights.parameterDefinition("GSD").description() == views.parameterDefinition("GSD").description()
        assert CJK.search(OvpProvider().longName())
        assert QCoreApplication.translate("OvpPlugin", "Plan a site…") == "规划场地…"
    finally:
        remove_translator(translator)
    assert RoughModelAlgorithm().displayName() == english.displayName() == "Rough model and safe-flying zone"
    assert PlanViewsAlgorithm().displayName() == "Plan optimised views"
    assert PlanFlightsAlgorithm().displayName() == "Plan flights per drone"


def test_plugin_constructor_follows_user_locale(qgis_processing, qm_dir, monkeypatch):
    import ovp_planner
    from ovp_planner.ovp_plugin import translation

    monkeypatch.setattr(translation, "I18N_DIR", str(qm_dir))
    settings = QgsSettings()
    old = settings.value("locale/userLocale", None)
    settings.setValue("locale/userLocale", "zh-Hans")
    try:
        plugin = ovp_planner.classFactory(None)
        try:
            assert plugin.translator is not None
            assert plugin.tr("Plan a site…") == "规划场地…"
            plugin.initProcessing()
            alg = QgsApplication.processingRegistry().algorithmById("ovp:roughmodel")
            assert alg.displayName() == "粗略模型与安全飞行区"
        finally:
            plugin.unload()
        assert plugin.translator is None
        assert plugin.tr("Plan a site…") == "Plan a site…"
    finally:
        if old is None:
            settings.remove("locale/userLocale")
        else:
            settings.setValue("locale/userLocale", old)


def test_no_translator_for_english(qgis_processing, qm_dir):
    from ovp_planner.ovp_plugin.translation import install_translator

    assert install_translator("en_US", str(qm_dir)) is None


def test_every_algorithm_reads_in_chinese(ovp_plugin, qm_dir):
    """Under zh_CN every ovp: algorithm's name, group, help and every parameter's label and
    help (with its unit and default) are Chinese; names and ids never change."""
    from ovp_planner.ovp_plugin.translation import install_translator, remove_translator
    from qgis.core import QgsProcessingModelAlgorithm

    provider = QgsApplication.processingRegistry().providerById("ovp")
    assert provider is not None
    english = {a.id(): a.displayName() for a in provider.algorithms()}
    translator = install_translator("zh_CN", str(qm_dir))
    assert translator is not None
    try:
        checked = helped = 0
        for template in provider.algorithms():
            if isinstance(template, QgsProcessingModelAlgorithm):
                continue  # the model's name is in its .model3
            alg = template.create()
            assert CJK.search(alg.displayName()), alg.id()
            assert CJK.search(alg.group()), alg.id()
            assert CJK.search(alg.shortHelpString()), alg.id()
            assert alg.id() == template.id()
            for p in alg.parameterDefinitions():
                assert CJK.search(p.description()), f"{alg.id()} {p.name()}: {p.description()!r}"
                if p.help():
                    assert CJK.search(p.help()), f"{alg.id()} {p.name()}: {p.help()!r}"
                    helped += 1
            checked += 1
        assert checked >= 9 and helped >= 100, (checked, helped)
    finally:
        remove_translator(translator)
    assert {a.id(): a.create().displayName() for a in provider.algorithms()} == english
