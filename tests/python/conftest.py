"""Shared fixtures: the trajlab tool and the source tree, given by ctest (tests/CMakeLists.txt)."""

import os
import pathlib
import subprocess

import pytest


@pytest.fixture(scope="session")
def source_dir():
    return pathlib.Path(os.environ["TRAJLAB_SOURCE_DIR"])


@pytest.fixture(scope="session")
def cli():
    """Runs `trajlab ARGS`; fails the test with its output when it exits non-zero."""
    tool = os.environ["TRAJLAB_CLI"]

    def run(*args):
        done = subprocess.run([tool, *map(str, args)], capture_output=True, text=True)
        assert done.returncode == 0, done.stdout + done.stderr
        return done.stdout

    return run


@pytest.fixture(scope="session")
def turtlebot_map(source_dir):
    return source_dir / "tests/data/rosmaps/turtlebot3_world/map.yaml"
