"""Shared fixtures of the Python tests (run by ctest: tests/python/CMakeLists.txt sets
PYTHONPATH to the build's package and DUET_CLI, DUET_SOURCE_DIR, DUET_BUILD_DIR and
DUET_DATA_DIR)."""
import json
import os
import pathlib
import subprocess

import pytest

SOURCE = pathlib.Path(os.environ.get("DUET_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def source_dir():
    return SOURCE


@pytest.fixture(scope="session")
def examples():
    return SOURCE / "examples"


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("DUET_CLI", str(SOURCE / "build" / "bin" / "duet"))
    if not os.path.exists(path):
        pytest.skip(f"the duet command is not built ({path})")

    def run(*args, check=True):
        """Run `duet ARGS`; the parsed JSON of stdout when --json is among ARGS."""
        done = subprocess.run([path, *map(str, args)], capture_output=True, text=True, cwd=SOURCE)
        if check and done.returncode not in (0, 1):
            raise AssertionError(f"duet {' '.join(map(str, args))} exited {done.returncode}: {done.stderr}")
        return json.loads(done.stdout) if "--json" in args else done

    return run


@pytest.fixture(scope="session")
def data_dir():
    d = pathlib.Path(os.environ.get("DUET_DATA_DIR", SOURCE.parent / "shared" / "data"))
    if not d.is_dir():
        pytest.skip(f"no benchmark data at {d}")
    return d
