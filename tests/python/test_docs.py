"""docs/python.md: its study runs and does what it says; so does its engine example."""
import os
import re
import subprocess
import sys

import pytest


def blocks(source_dir):
    text = (source_dir / "docs" / "python.md").read_text()
    return re.findall(r"```python\n(.*?)```", text, re.S)


def run(code, cwd):
    return subprocess.run([sys.executable, "-c", code], cwd=cwd, capture_output=True, text=True, timeout=300,
                          env=os.environ.copy())


def test_the_study_runs_prints_the_mean_ratio_and_plots_it(source_dir, tmp_path):
    study = blocks(source_dir)[0]
    assert "generate_picker" in study and 25 <= len(study.strip().splitlines()) <= 40
    done = run(study, tmp_path)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    assert sum(line.startswith("seed ") for line in lines) == 20
    mean = float(re.search(r"mean ratio tom / exact over 20 instances: ([0-9.]+)", done.stdout).group(1))
    ratios = [float(t) / float(e) for t, e in re.findall(r"tom ([0-9.]+) .*exact ([0-9.]+)", done.stdout)]
    assert len(ratios) == 20 and min(ratios) >= 1.0 - 1e-3  # the exact method is never worse
    assert mean == pytest.approx(sum(ratios) / 20, abs=2e-3)
    png = tmp_path / "tom-ratio.png"
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" and png.stat().st_size > 5000


def test_the_engine_example_prints_what_it_says(source_dir, tmp_path):
    code = blocks(source_dir)[1]
    done = run(code, tmp_path)
    assert done.returncode == 0, done.stderr
    claimed = [c.strip() for c in re.findall(r"# (.*)", code)]
    assert done.stdout.split("\n")[:2] == claimed
