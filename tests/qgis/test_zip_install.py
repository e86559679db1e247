"""``make zip``'s plugin installed into a fresh QGIS profile, as "Install from ZIP" does:
``qgis_process.bin list`` shows every ``ovp:`` algorithm, loaded from the profile's copy (not
the repository), and with a required package missing (simulated) the plugin lists none and
says why in one line, without a traceback.

Debian's ``/usr/bin/qgis_process`` wrapper is broken (``--noversioncheck``), so the binary
``qgis_process.bin`` is called directly.
"""

from __future__ import annotations

import configparser
import importlib.util
import os
import shutil
import subprocess
import sysconfig
import zipfile
from pathlib import Path

import pytest

try:
    import qgis.core  # noqa: F401 (only to decide between skip and fail)
except ImportError:
    if os.environ.get("OVP_REQUIRE_QGIS") == "1":
        raise
    pytest.skip("qgis is not importable (OVP_REQUIRE_QGIS=1 makes this an error)", allow_module_level=True)

pytestmark = pytest.mark.qgis

QGIS_PROCESS = shutil.which("qgis_process.bin") or "/usr/bin/qgis_process.bin"
TIMEOUT = 600

if not os.path.exists(QGIS_PROCESS):
    if os.environ.get("OVP_REQUIRE_QGIS") == "1":
        raise RuntimeError(f"{QGIS_PROCESS} not found (OVP_REQUIRE_QGIS=1)")
    pytest.skip("qgis_process.bin is not installed", allow_module_level=True)


def _repo_root() -> Path:
    import ovp_planner

    return Path(ovp_planner.__file__).resolve().parent


def _zip_tool():
    spec = importlib.util.spec_from_file_location("ovp_zip_plugin", _repo_root() / "tools" / "zip_plugin.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def expected_algorithms(plugin) -> list[str]:
    """What the provider has in this process (the repository's copy)."""
    ids = sorted(a.id() for a in plugin.provider.algorithms())
    assert len(ids) >= 9 and all(i.startswith("ovp:") for i in ids)
    return ids


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """The zip built by tools/zip_plugin.py, unpacked into ``<root>/profiles/default/python/
    plugins`` and enabled in that profile's QGIS3.ini; ``run(*args, **env)`` calls
    qgis_process with QGIS pointed at ``<root>``."""
    root = tmp_path_factory.mktemp("zip_install")
    archive = Path(_zip_tool().build(str(root / "dist" / "ovp_planner.zip")))
    profile = root / "profiles" / "default"
    plugins = profile / "python" / "plugins"
    plugins.mkdir(parents=True)
    with zipfile.ZipFile(archive) as z:
        names = z.namelist()
        z.extractall(plugins)
    (profile / "QGIS").mkdir()
    (profile / "QGIS" / "QGIS3.ini").write_text("[PythonPlugins]\novp_planner=true\n", encoding="utf-8")
    purelib = sysconfig.get_paths()["purelib"]
    # The venv has ovp_planner as an editable install: a .pth hook, which PYTHONPATH entries
    # never run, and no package folder, so the profile's copy is the only ovp_planner there.
    assert not (Path(purelib) / "ovp_planner").exists()
    env = {k: v for k, v in os.environ.items()
           if not k.startswith("QGIS_") and k not in ("PYTHONPATH", "PYTHONHOME", "PYTHONDONTWRITEBYTECODE")}
    env.update(QGIS_CUSTOM_CONFIG_PATH=str(root), PYTHONPATH=purelib, QT_QPA_PLATFORM="offscreen")

    def run(*args: str, pythonpath: str | None = None, **more: str) -> subprocess.CompletedProcess:
        extra = {"PYTHONPATH": f"{pythonpath}{os.pathsep}{purelib}"} if pythonpath else {}
        return subprocess.run([QGIS_PROCESS, *args], env={**env, **extra, **more}, cwd=str(root),
                              capture_output=True, text=True, timeout=TIMEOUT)

    run.root, run.plugin_dir, run.names = root, plugins / "ovp_planner", names
    return run


def test_zip_holds_the_plugin_and_no_development_files(installed):
    names = installed.names
    assert names and all(n.startswith("ovp_planner/") for n in names)
    rel = {n[len("ovp_planner/"):] for n in names}
    for needed in ("__init__.py", "metadata.txt", "LICENSE", "ovp_plugin/plugin.py", "ovp_plugin/deps.py",
                   "ovp_plugin/dialog.py", "ovp_plugin/task.py", "ovp_plugin/icons/ovp.svg",
                   "processing/provider.py", "core/__init__.py"):
        assert needed in rel, needed
    assert any(n.startswith("i18n/") and n.endswith(".qm") for n in rel)
    assert not any(n.startswith(("tests/", "tools/", "bench/", "docs/", ".ci/")) for n in rel)
    assert not {"Makefile", "pyproject.toml", ".gitignore"} & rel
    assert not any("__pycache__" in n or n.endswith(".pyc") for n in rel)
    for n in rel:  # every module of the zip compiles
        if n.endswith(".py"):
            path = installed.plugin_dir / n
            compile(path.read_text(encoding="utf-8"), str(path), "exec")
    meta = configparser.ConfigParser(interpolation=None)
    meta.optionxform = str
    meta.read(installed.plugin_dir / "metadata.txt", encoding="utf-8")
    general = meta["general"]
    for key in ("name", "qgisMinimumVersion", "description", "about", "version", "author", "email",
                "repository", "tracker", "homepage", "tags", "changelog", "icon"):
        assert general.get(key, "").strip(), key
    assert general["hasProcessingProvider"] == "yes"
    assert general["version"] in general["changelog"]
    assert (installed.plugin_dir / general["icon"]).is_file()
    for package in ("shapely", "trimesh", "pymavlink", "numpy", "embreex", "numba"):
        assert package in general["about"], package


def test_fresh_profile_lists_every_algorithm_from_the_installed_copy(installed, expected_algorithms):
    res = installed("list", PYTHONVERBOSE="1")  # verbose imports: which file each module came from
    assert res.returncode == 0, res.stderr[-3000:]
    listed = sorted({ln.split()[0] for ln in res.stdout.splitlines() if ln.strip().startswith("ovp:")})
    assert listed == expected_algorithms
    plugin_dir = str(installed.plugin_dir)
    assert f"{plugin_dir}/processing/provider.py" in res.stderr
    assert f"{plugin_dir}/core/" in res.stderr
    repo = str(_repo_root())
    for sub in ("processing", "core", "ovp_plugin"):
        assert f"{repo}/{sub}/" not in res.stderr, f"the repository's {sub}/ was imported"
    assert "Traceback" not in res.stderr
    plugins = installed("plugins")
    assert plugins.returncode == 0 and "* ovp_planner" in plugins.stdout


def test_missing_module_lists_no_algorithm_and_says_why_in_one_line(installed, tmp_path):
    """pymavlink not installed (simulated: a package that fails as a missing one would)."""
    shadow = tmp_path / "shadow" / "pymavlink"
    shadow.mkdir(parents=True)
    (shadow / "__init__.py").write_text(
        'raise ModuleNotFoundError("No module named \'pymavlink\'", name="pymavlink")\n', encoding="utf-8")
    res = installed("list", pythonpath=str(shadow.parent))
    assert res.returncode == 0, res.stderr[-3000:]
    assert not [ln for ln in res.stdout.splitlines() if "ovp:" in ln]
    ours = [ln for ln in res.stderr.splitlines() if ln.startswith("OVP Planner:")]
    assert len(ours) == 1, res.stderr
    assert "pymavlink>=2.4.40 (not installed)" in ours[0]
    assert "-m pip install --user" in ours[0] and "'pymavlink>=2.4.40'" in ours[0]
    assert "Traceback" not in res.stderr and "error starting plugin" not in res.stderr
