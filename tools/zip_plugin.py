"""Build dist/ovp_planner.zip for QGIS's "Install from ZIP" and the plugin repository.

The zip holds the working tree's plugin files (tracked, plus new files not ignored by git, so
that the zip is what the tree runs; deleted files are left out) under a folder
``ovp_planner/``, without tests and development files, plus the compiled translations
(``i18n/*.qm``, which git ignores).  ``metadata.txt`` is checked first: a key the plugin
repository requires that is missing or empty stops the build, and nothing is written.
"""

from __future__ import annotations

import configparser
import glob
import os
import subprocess
import sys
import zipfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
#: top-level entries that stay out of the plugin
EXCLUDE = ("tests/", "bench/", "tools/", "docs/", ".ci/", ".gitignore", "Makefile", "pyproject.toml", "setup.py")
#: what plugins.qgis.org refuses a plugin without
REQUIRED_METADATA = ("name", "qgisMinimumVersion", "description", "about", "version", "author", "email",
                     "repository")


def plugin_files() -> list[str]:
    out = subprocess.run(["git", "ls-files", "--cached", "--others", "--exclude-standard"], cwd=ROOT,
                         capture_output=True, text=True, check=True).stdout
    files = [f for f in out.splitlines() if not f.startswith(EXCLUDE) and os.path.isfile(os.path.join(ROOT, f))]
    files += [os.path.relpath(p, ROOT) for p in glob.glob(os.path.join(ROOT, "i18n", "*.qm"))]
    return sorted(set(files))


def metadata_problems(path: str = os.path.join(ROOT, "metadata.txt")) -> list[str]:
    """Required keys of ``metadata.txt``'s ``[general]`` that are missing or empty."""
    parser = configparser.ConfigParser(interpolation=None)
    parser.optionxform = str  # keys are case-sensitive (qgisMinimumVersion)
    if not parser.read(path, encoding="utf-8") or not parser.has_section("general"):
        return [f"{path}: no [general] section"]
    general = parser["general"]
    return [f"metadata.txt: {key} is missing or empty" for key in REQUIRED_METADATA if not general.get(key, "").strip()]


def build(dest: str) -> str:
    problems = metadata_problems()
    if problems:
        raise SystemExit("; ".join(problems))
    os.makedirs(os.path.dirname(os.path.abspath(dest)), exist_ok=True)
    tmp = dest + ".tmp"
    with zipfile.ZipFile(tmp, "w", zipfile.ZIP_DEFLATED) as z:
        for f in plugin_files():
            z.write(os.path.join(ROOT, f), f"ovp_planner/{f}")
    os.replace(tmp, dest)
    return dest


if __name__ == "__main__":
    print(build(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "dist", "ovp_planner.zip")))
