"""pytest set-up: the package from the build tree (build/python, or RBSIM_BUILD_DIR/python) and the CLI beside it."""

import os
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("RBSIM_BUILD_DIR", os.path.join(ROOT, "build"))
sys.path.insert(0, os.path.join(BUILD, "python"))

import pytest  # noqa: E402


@pytest.fixture(scope="session")
def root():
    return ROOT


@pytest.fixture(scope="session")
def cli():
    return os.path.join(BUILD, "bin", "rbsim")


@pytest.fixture(scope="session")
def examples_dir():
    return os.path.join(ROOT, "examples")
