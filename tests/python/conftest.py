# pytest set-up for the Python module tests (run by ctest as `python_tests`): the source tree,
# the CLI binaries and one workspace-sphere cache per session, all from the ctest environment.
import os
import pathlib

import pytest


def _env_dir(name):
    value = os.environ.get(name)
    if not value:
        pytest.fail("%s is not set: run these tests through ctest (python_tests)" % name)
    return pathlib.Path(value)


@pytest.fixture(scope="session")
def src():
    return _env_dir("GRASPGEN_SOURCE_DIR")


@pytest.fixture(scope="session")
def bindir():
    return _env_dir("GRASPGEN_BIN_DIR")


@pytest.fixture(scope="session", autouse=True)
def cache(tmp_path_factory):
    # every job reads $GRASPGEN_CACHE when it is read: one fresh cache for the session
    d = tmp_path_factory.mktemp("cache")
    os.environ["GRASPGEN_CACHE"] = str(d)
    return d
