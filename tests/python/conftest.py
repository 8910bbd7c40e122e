"""Shared fixtures: the CLI's outputs for the default scenario and the library,
to compare the Python module's results with (CTest sets LABRADOR_EXE,
LABRADOR_SOURCE_DIR and PYTHONPATH; tests/CMakeLists.txt)."""

import json
import os
import pathlib
import subprocess

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("LABRADOR_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
LIBRARY_DIR = SOURCE_DIR / "scenarios" / "library"


def library_files():
    return sorted(LIBRARY_DIR.glob("*.toml"))


@pytest.fixture(scope="session")
def cli():
    exe = os.environ.get("LABRADOR_EXE")
    if not exe:
        pytest.fail("LABRADOR_EXE must name the labrador executable (ctest sets it)")
    return exe


@pytest.fixture(scope="session")
def cli_outputs(cli, tmp_path_factory):
    """Directory of the CLI's results: default/ for the built-in default, and one per library scenario."""
    out = tmp_path_factory.mktemp("cli")
    subprocess.run([cli, "run", "-q", "-o", str(out / "default")], check=True)
    subprocess.run([cli, "run", "-q", "-o", str(out / "library"), str(LIBRARY_DIR)], check=True)
    return out


def read_summary(directory):
    """summary.json, less the scenario name and source it adds to the run's summary."""
    with open(directory / "summary.json", encoding="utf-8") as f:
        summary = json.load(f)
    return summary, summary.pop("scenario"), summary.pop("source")


def import_example(name):
    """A module of python/examples/, imported as the tests' process and Dask's workers find it."""
    import importlib
    import sys

    examples = str(SOURCE_DIR / "python" / "examples")
    if examples not in sys.path:
        sys.path.insert(0, examples)
    return importlib.import_module(name)
