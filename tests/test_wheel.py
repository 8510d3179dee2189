"""A wheel of the checkout, installed in a fresh venv outside it, parses and runs the demo.

The wheel is built from a copy of the checkout's sources in a temporary directory, so no
`build/` left by an earlier build can put a file in it that pyproject.toml no longer ships,
and the checkout is not written to. pip builds it with build isolation: the project's venv
has setuptools 65 and no `wheel`, older than `build-system.requires`, and an isolated build is
what `pip install .` does for a user.

The fresh venv gets the wheel with `--no-deps`, and its dependencies through a `.pth` file
naming this interpreter's site-packages: installing gtsam, scipy, matplotlib and the rest
from an index would take minutes (and a network) for nothing the test is about. A path line
in a `.pth` only appends that directory to sys.path, after the venv's own site-packages; the
`.pth` files inside it (the checkout's editable finder among them) are not run.
`test_the_fresh_venv_sees_only_the_wheel` checks that.
"""

from __future__ import annotations

import json
import os
import shutil
import site
import subprocess
import sys
import tomllib
import zipfile
from pathlib import Path

import pytest

from language.wordnet import wordnet

REPO = Path(__file__).resolve().parents[1]
PYPROJECT = tomllib.loads((REPO / "pyproject.toml").read_text(encoding="utf-8"))["tool"]["setuptools"]
# Everything outside the venv: no PYTHONPATH pointing back at the checkout.
ENV = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "PYTHONHOME")}

ISOLATION_PROBE = """
import json, sys
import bridge, language, mapper, policy
from bridge.config import config_path
from policy.model import DEFAULT_MODEL
print(json.dumps({
    "files": [m.__file__ for m in (bridge, language, mapper, policy)],
    "configs": str(config_path()),
    "model": str(DEFAULT_MODEL),
    "path": sys.path,
    "editable": sorted(m for m in sys.modules if "editable" in m)
               + [repr(f) for f in sys.meta_path if "editable" in repr(f).lower()],
}))
"""


def run(command, cwd, timeout=600) -> subprocess.CompletedProcess:
    result = subprocess.run([str(c) for c in command], cwd=cwd, env=ENV, capture_output=True, text=True,
                            timeout=timeout)
    assert result.returncode == 0, f"{command} failed ({result.returncode}):\n{result.stdout}\n{result.stderr}"
    return result


def source_copy(target: Path) -> Path:
    """pyproject.toml, the README it names and every directory it installs from."""
    target.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(REPO / name, target / name)
    roots = {p.split(".")[0] for p in PYPROJECT["packages"] if p not in PYPROJECT["package-dir"]}
    roots |= set(PYPROJECT["package-dir"].values())
    for root in sorted(roots):
        shutil.copytree(REPO / root, target / root, ignore=shutil.ignore_patterns("__pycache__"))
    return target


@pytest.fixture(scope="module")
def installed(tmp_path_factory):
    """(wheel, venv, a working directory outside the checkout) with the wheel installed."""
    base = tmp_path_factory.mktemp("wheel")
    assert not base.resolve().is_relative_to(REPO)
    src, dist, venv, work = source_copy(base / "src"), base / "dist", base / "venv", base / "work"
    work.mkdir()
    run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--quiet", "-w", dist, src], cwd=work)
    wheel, = dist.glob("langmap-*.whl")
    run([sys.executable, "-m", "venv", "--without-pip", venv], cwd=work)
    python = venv / "bin" / "python"
    run([sys.executable, "-m", "pip", "--python", python, "install", "--no-deps", "--no-index", "--quiet", wheel],
        cwd=work)
    purelib = run([python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], cwd=work)
    Path(purelib.stdout.strip(), "langmap-test-dependencies.pth").write_text(
        "".join(f"{p}\n" for p in site.getsitepackages()), encoding="utf-8")
    return wheel, venv, work


def test_the_wheel_ships_every_package_the_configs_and_the_model(installed):
    wheel, _, _ = installed
    names = set(zipfile.ZipFile(wheel).namelist())
    roots = {p.split(".")[0] for p in PYPROJECT["packages"]}
    packages = {str(init.relative_to(REPO)) for root in roots for init in (REPO / root).rglob("__init__.py")}
    assert packages <= names, f"add to [tool.setuptools] packages in pyproject.toml: {sorted(packages - names)}"
    configs = {f"bridge/configs/{p.relative_to(REPO / 'configs')}" for p in (REPO / "configs").rglob("*")
               if p.is_file()}
    assert configs and configs <= names, f"configs missing from the wheel: {sorted(configs - names)}"
    models = {str(p.relative_to(REPO)) for p in (REPO / "policy" / "models").glob("*.json")}
    assert models and models <= names, f"models missing from the wheel: {sorted(models - names)}"


def test_the_fresh_venv_sees_only_the_wheel(installed):
    _, venv, work = installed
    probe = json.loads(run([venv / "bin" / "python", "-c", ISOLATION_PROBE], cwd=work).stdout)
    venv = venv.resolve()
    for path in (*probe["files"], probe["configs"], probe["model"]):
        assert Path(path).resolve().is_relative_to(venv), f"{path} is not from the fresh venv"
    assert Path(probe["configs"]).name == "configs" and Path(probe["configs"]).parent.name == "bridge"
    dependencies = {Path(p).resolve() for p in site.getsitepackages()}   # the .pth's lines (the venv may sit in the checkout)
    assert not [p for p in probe["path"]
                if p and Path(p).resolve().is_relative_to(REPO) and Path(p).resolve() not in dependencies]
    assert probe["editable"] == [], "the checkout's editable install leaked into the fresh venv"


def test_installed_langmap_parses(installed):
    _, venv, work = installed
    out = run([venv / "bin" / "langmap", "parse", "go to the hydrant behind the cone", "--json"], cwd=work)
    sdc, = json.loads(out.stdout)["sdcs"]
    assert (sdc["landmark"], sdc["nav_relation"], sdc["nav_landmark"]) == ("hydrant", "behind", "cone")


def test_installed_langmap_runs_the_demo(installed):
    _, venv, work = installed
    out = run([venv / "bin" / "langmap", "demo", "--json"], cwd=work, timeout=300)
    assert json.loads(out.stdout)["reached"] is True


def test_installed_langmap_finds_wordnet_where_the_checkout_does(installed):
    _, venv, work = installed
    probe = "from language.wordnet import wordnet; print(wordnet() is not None)"
    out = run([venv / "bin" / "python", "-c", probe], cwd=work)
    assert out.stdout.strip() == str(wordnet() is not None)
