"""Shared fixtures of the pytest files, and the skip convention of ctest."""
import os
import sys

import pytest

# The numpy samplers of python/bench are the tests' too.
sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "bench"))

SKIPPED_EXIT_CODE = 77  # ctest's SKIP_RETURN_CODE for these files


def pytest_sessionfinish(session, exitstatus):
    # Every test skipped (Mitsuba missing): exit 77 so that ctest reports the
    # file as skipped; a failure or a pass anywhere keeps pytest's status.
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    if reporter is None:
        return
    outcomes = {key: len(reporter.stats.get(key, [])) for key in ("passed", "failed", "error", "skipped")}
    if outcomes["skipped"] > 0 and outcomes["passed"] == outcomes["failed"] == outcomes["error"] == 0:
        session.exitstatus = SKIPPED_EXIT_CODE


@pytest.fixture
def cli():
    """The warpbench executable of this build (ctest sets WARPBENCH_CLI)."""
    path = os.environ.get("WARPBENCH_CLI")
    if not path:
        pytest.fail("WARPBENCH_CLI is not set: run the tests through ctest")
    return path


@pytest.fixture
def source_dir():
    return os.environ.get("WARPBENCH_SOURCE_DIR", os.path.join(os.path.dirname(__file__), "..", ".."))
