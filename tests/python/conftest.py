"""Shared fixtures of the Python tests (run by CTest: tests/CMakeLists.txt sets the environment)."""

import os
import pathlib

import pytest

SOURCE_DIR = pathlib.Path(os.environ.get("FORMATION_SOURCE_DIR", pathlib.Path(__file__).parents[2]))
BINARY_DIR = pathlib.Path(os.environ.get("FORMATION_BINARY_DIR", SOURCE_DIR / "build"))


@pytest.fixture
def pentagon():
    """The paper's fleet, by absolute path (so the CLI and the module name the same file)."""
    return str(SOURCE_DIR / "models" / "pentagon5.xml")


@pytest.fixture
def formation_cli():
    return str(BINARY_DIR / "formation")
