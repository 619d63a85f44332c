"""fmpy tests of every built FMU (dist/*.fmu): validation, the report's load program against the
closed form, and the fmpy command line."""

import glob
import math
import os
import subprocess
import sys

import numpy as np
import pytest
from fmpy import simulate_fmu
from fmpy.validation import validate_fmu

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FMUS = sorted(glob.glob(os.path.join(ROOT, "dist", "*.fmu")))
SLIDING_BLOCK = os.path.join(ROOT, "dist", "SlidingBlock.fmu")
LOAD_PROGRAM = os.path.join(ROOT, "examples", "sliding_block_load_program.csv")


def test_fmus_were_built():
    assert SLIDING_BLOCK in FMUS, "run ./build_fmu.sh first"


@pytest.mark.parametrize("fmu", FMUS, ids=os.path.basename)
def test_validate_fmu_reports_no_problem(fmu):
    assert validate_fmu(fmu) == []


def load_program():
    data = np.genfromtxt(LOAD_PROGRAM, delimiter=",", names=True)
    return np.array([tuple(r) for r in data], dtype=[(n, np.float64) for n in data.dtype.names])


def test_sliding_block_reproduces_closed_form_pulling_reaction():
    # Report 3.1 load program: 200 N normal force on [0, 1], 90 mm pull on [1, 2]. With omega = 1
    # and the default slope a1 = -6.66e-10 m/N, mu(s) = mu0 (1 + c p ds)^-n ~ mu0 exp(-c p s)
    # (DESIGN.md), p = 20 MPa; pulling reaction = mu(s) * 200 N within 0.5 % (issue).
    result = simulate_fmu(SLIDING_BLOCK, start_time=0.0, stop_time=2.0, output_interval=0.1, input=load_program(),
                          output=["pulling_reaction", "mu_avg", "normal_force", "max_wear_depth"])
    c, p, mu0 = 6.66e-7, 20.0, 0.1  # per N/mm, MPa
    checked = 0
    for row in result:
        if row["time"] < 1.25:
            continue
        s = 90.0 * (row["time"] - 1.0)  # mm of slide
        expected = mu0 * math.exp(-c * p * s) * 200.0
        assert abs(row["pulling_reaction"] - expected) / expected < 5e-3, (row, expected)
        assert abs(row["normal_force"] - 200.0) < 1e-6 * 200.0
        checked += 1
    assert checked >= 7
    assert result["max_wear_depth"][-1] > 0.0


@pytest.mark.parametrize("fmu", FMUS, ids=os.path.basename)
def test_fmpy_command_line_simulates(fmu, tmp_path):
    out = tmp_path / "out.csv"
    fmpy_cli = os.path.join(os.path.dirname(sys.executable), "fmpy")
    cmd = [fmpy_cli, "simulate", fmu, "--input-file", LOAD_PROGRAM,
           "--output-interval", "0.1", "--stop-time", "2", "--output-file", str(out)]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    lines = out.read_text().strip().splitlines()
    assert len(lines) > 20 and "pulling_reaction" in lines[0]
