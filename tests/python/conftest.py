"""Shared set-up of the Python suite: where the examples and the command-line program are.

ctest runs it with PYTHONPATH pointing at build/python and PERICONTACT_EXE at the program."""
import os
import subprocess

import pytest

SOURCE = os.path.normpath(os.path.join(os.path.dirname(__file__), "..", ".."))
EXAMPLES = os.path.join(SOURCE, "examples")
EXE = os.environ.get("PERICONTACT_EXE", os.path.join(SOURCE, "build", "pericontact"))


def run_cli(*args, cwd=None):
    """Runs the command line; returns (exit code, stdout, stderr)."""
    done = subprocess.run([EXE, *map(str, args)], cwd=cwd, capture_output=True, text=True,
                          env={**os.environ, "OMP_WAIT_POLICY": "PASSIVE"})
    return done.returncode, done.stdout, done.stderr


def without_timings(value):
    """A summary with the wall-clock figures removed (they differ from run to run)."""
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items() if "seconds" not in k}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


@pytest.fixture
def example():
    return lambda name: os.path.join(EXAMPLES, name)
