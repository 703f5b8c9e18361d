"""Shared fixtures: the programs of the build (RRL_BIN, set by ctest) and controller files
they write once per session."""

import json
import os
import pathlib
import subprocess

import pytest

BIN = pathlib.Path(os.environ.get("RRL_BIN", pathlib.Path(__file__).parents[2] / "build" / "bin"))


def run_program(name, *args):
    """Runs build/bin/NAME with args; its stdout (fails the test on a non-zero exit)."""
    result = subprocess.run([str(BIN / name), *map(str, args)], capture_output=True, text=True)
    assert result.returncode == 0, f"{name} {' '.join(map(str, args))}: {result.stderr}"
    return result.stdout


def learn_with_program(out, scheme, trials, seed, *extra):
    """pendulum_swingup's controller-0.json for one controller of `scheme`."""
    run_program("pendulum_swingup", "--scheme", scheme, "--trials", trials, "--controllers", 1,
                "--seed", seed, "--threads", 1, "--quiet", "--out", out, *extra)
    return pathlib.Path(out) / "controller-0.json"


@pytest.fixture(scope="session")
def robust_controller(tmp_path_factory):
    """A vg-robust pendulum controller of 150 trials, written by pendulum_swingup."""
    return learn_with_program(tmp_path_factory.mktemp("robust"), "vg-robust", 150, 2)


def same_controller_files(a, b):
    """Asserts that two controller files are the same: byte for byte, or, when either carries a
    top-level "provenance" (who wrote it, when), the same JSON without it."""
    text_a, text_b = pathlib.Path(a).read_text(), pathlib.Path(b).read_text()
    data_a, data_b = json.loads(text_a), json.loads(text_b)
    if "provenance" in data_a or "provenance" in data_b:
        data_a.pop("provenance", None)
        data_b.pop("provenance", None)
        assert json.dumps(data_a) == json.dumps(data_b)
    else:
        assert text_a == text_b
