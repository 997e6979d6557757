"""Shared paths of the Python tests (ctest sets them; defaults for a manual pytest run)."""

import os
import pathlib
import sys

import pytest

SOURCE_DIR = pathlib.Path(
    os.environ.get("SUBGRADE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))
BUILD_DIR = pathlib.Path(os.environ.get("SUBGRADE_BUILD_DIR", SOURCE_DIR / "build"))
EXAMPLES = SOURCE_DIR / "examples"
sys.path.insert(0, str(EXAMPLES))


@pytest.fixture
def tmp_out(tmp_path):
    """A fresh folder for one test's outputs."""
    return tmp_path
