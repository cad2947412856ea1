"""The `compiles` marker (conftest.py) that tests/run.sh --quick deselects: a test that runs a compiler
without it fails, so the quick selection cannot quietly grow the slow tests."""

from __future__ import annotations

import os
import subprocess
import sys

from conftest import ROOT

CASES = '''
import subprocess
import pytest

def test_unmarked():
    subprocess.run(["g++", "--version"], capture_output=True)

@pytest.mark.compiles
def test_marked():
    subprocess.run(["g++", "--version"], capture_output=True)

def test_no_compiler():
    subprocess.run(["true"])

def test_by_the_cache_fixture(cache):
    subprocess.run(["g++", "--version"], capture_output=True)
'''


def test_a_test_that_runs_a_compiler_unmarked_fails(tmp_path):
    (tmp_path / "test_cases.py").write_text(CASES)
    env = dict(os.environ, PYTHONPATH=str(ROOT / "tests" / "compiler"))
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-p", "conftest", "-rf",
                           str(tmp_path / "test_cases.py")], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert "1 failed, 3 passed" in done.stdout, done.stdout
    assert "FAILED test_cases.py::test_unmarked - " in done.stdout, done.stdout
    assert "this test runs a compiler (g++ --version) but is not marked @pytest.mark.compiles" in done.stdout, done.stdout
    quick = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", "-p", "conftest",
                            "-m", "not compiles", str(tmp_path / "test_cases.py")], cwd=tmp_path, env=env,
                           capture_output=True, text=True)
    assert "1 failed, 1 passed, 2 deselected" in quick.stdout, quick.stdout
