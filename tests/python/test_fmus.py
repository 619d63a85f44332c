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
BUT = os.path.join(ROOT, "dist", "BendingUnderTension.fmu")
LOAD_PROGRAM = os.path.join(ROOT, "examples", "sliding_block_load_program.csv")
# Per FMU: its load program, and a stop time and output interval short enough for a test.
CLI_RUNS = {
    "SlidingBlock.fmu": ("sliding_block_load_program.csv", "2", "0.1"),
    "BendingUnderTension.fmu": ("bending_under_tension_load_program.csv", "0.1", "0.0033333333333333335"),
    "DrawBead.fmu": ("draw_bead_load_program.csv", "0.03", "0.001"),
    "Cutting.fmu": ("cutting_load_program.csv", "0.05", "0.002"),
    # The press line's system models run on their default inputs; their first output is named.
    "CrankPress.fmu": (None, "2", "0.01"),
    "ToolLife.fmu": (None, "1", "0.01"),
}
FIRST_OUTPUT = {"CrankPress.fmu": "tool_displacement", "ToolLife.fmu": "wear_per_stroke"}
sys.path.insert(0, os.path.join(ROOT, "examples"))
# ctypes callbacks handed to fmpy's logger proxy: they must outlive every FMU that may call them.
_KEEP_ALIVE = []


def test_fmus_were_built():
    assert SLIDING_BLOCK in FMUS and BUT in FMUS, "run ./build_fmu.sh first"


@pytest.mark.parametrize("fmu", FMUS, ids=os.path.basename)
def test_validate_fmu_reports_no_problem(fmu):
    assert validate_fmu(fmu) == []


def load_program():
    data = np.genfromtxt(LOAD_PROGRAM, delimiter=",", names=True)
    return np.array([tuple(r) for r in data], dtype=[(n, np.float64) for n in data.dtype.names])


def test_sliding_block_reproduces_closed_form_pulling_reaction():
    # Report 3.1 load program: 200 N normal force on [0, 1], 90 mm pull on [1, 2]. With omega = 1
    # and the default slope a1 = -6.66e-10 m/N, mu(s) = mu0 (1 + c p ds)^-n ~ mu0 exp(-c p s)
    # (docs/verification.md), p = 20 MPa; pulling reaction = mu(s) * 200 N within 0.5 % (issue).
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
    program, stop, interval = CLI_RUNS[os.path.basename(fmu)]
    inputs = ["--input-file", os.path.join(ROOT, "examples", program)] if program else []
    cmd = [fmpy_cli, "simulate", fmu, *inputs,
           "--output-interval", interval, "--stop-time", stop, "--output-file", str(out)]
    done = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr
    lines = out.read_text().strip().splitlines()
    assert len(lines) > 20 and FIRST_OUTPUT.get(os.path.basename(fmu), "pulling_reaction") in lines[0]


def test_bending_under_tension_pull_over_the_corner_against_capstan_and_f3():
    # Report 3.2 load program for 3 mm of pull (45 steps of 1/300 s), c = 0 so that mu = 0.078:
    # back tension = F3 = 2 mu F_BH = 235.2 N within 1 % (issue); F2 between the capstan value
    # 2 mu F_BH exp(mu pi/2) = 265.9 N and that plus the rigid-plastic bending bound
    # sigma' t^2 / (2R + t) <= 35 N (docs/verification.md); blank holder contact force = 1507.7 N within
    # 0.1 % once applied; every step converged; the largest die wear on the corner arc.
    import bending_under_tension_fmpy as but
    result = but.simulate(stop_time=0.15, start_values={"mu_a1": 0.0})
    assert result["converged"].all()
    mu, f_bh = 0.078, 1507.7
    f3 = 2 * mu * f_bh
    capstan = f3 * math.exp(mu * math.pi / 2)
    last = result[-1]
    assert abs(last["back_tension"] - f3) < 0.01 * f3, last
    assert capstan < last["pulling_reaction"] < capstan + 35.0, last
    loaded = result[result["time"] > 0.06]
    assert np.all(np.abs(loaded["blank_holder_normal_force"] - f_bh) < 1e-3 * f_bh)
    die_wear, die_s, _, _ = but.stations()
    final = np.array([last[n] for n in die_wear])
    assert final.max() > 0.0
    assert die_s[int(np.argmax(final))] <= math.pi * 5.0 / 2, die_s[int(np.argmax(final))]


def test_bending_under_tension_report_run_converges_through_fmpy():
    # The report's whole BUT run with the FMU's defaults: 30 mm of pull in 300 steps (output
    # interval 1/300 s). Every step converged; in steady sliding (past 5 mm) F2 lies between the
    # capstan value for the softened mu and that for mu0 plus the bending bound (35 N, docs/verification.md);
    # the largest die wear is on the corner arc at 10, 20 and 30 mm.
    import bending_under_tension_fmpy as but
    result = but.simulate()
    assert result["converged"].all()
    pull = 1e3 * result["tool_displacement"]
    assert pull[-1] > 29.8
    steady = result[pull > 5.0]
    f_bh = 1507.7
    low = 2 * steady["mu_avg"] * f_bh * np.exp(steady["mu_avg"] * math.pi / 2)
    high = 2 * 0.078 * f_bh * math.exp(0.078 * math.pi / 2) + 35.0
    assert np.all((low < steady["pulling_reaction"]) & (steady["pulling_reaction"] < high))
    assert np.all(np.abs(steady["blank_holder_normal_force"] - f_bh) < 1e-3 * f_bh)
    die_wear, die_s, _, _ = but.stations()
    for target in (10.0, 20.0, 30.0):
        k = int(np.argmin(np.abs(pull - target)))
        wear = np.array([result[n][k] for n in die_wear])
        assert die_s[int(np.argmax(wear))] <= math.pi * 5.0 / 2, (target, die_s[int(np.argmax(wear))])
    # The report's strip does not neck: its thinning stays below the plane-strain necking limit
    # 1 - exp(-n), n = 0.21 (a 2000 N blank holder passes it at 2.9 mm, tests/process_window.rs).
    assert np.all(result["max_thinning"] < 1.0 - math.exp(-0.21)), result["max_thinning"].max()
    assert np.all(np.diff(result["max_plastic_strain"]) >= 0.0)


def test_draw_bead_report_run_converges_through_fmpy_and_balances_the_strip(tmp_path):
    # The report's whole DBS run with the FMU's defaults (6.35 mm of bead in 20 steps, 20 mm of
    # draw in 200), friction on in both phases, through the example script. Every step converged;
    # at every step the strip's free body balances from the outputs: F_D against the rollers' x
    # forces, the rollers' and guides' vertical forces summing to zero, within the 0.1 %
    # of the largest force (Newton stops at 1e-6 of the force scale).
    import draw_bead_fmpy as dbs
    result = dbs.simulate()
    assert result["converged"].all()
    # The recorded inputs lag by one step (fmpy sets them at the start of a step).
    assert 1e3 * result["tool_displacement"][-1] > 19.8 and 1e3 * result["bead_displacement"][-1] > 6.34
    f_d, f_c = result["pulling_reaction"], result["clamping_force"]
    x = result["left_lower_roller_force_x"] + result["upper_roller_force_x"] + result["right_lower_roller_force_x"]
    y = (result["left_lower_roller_force_y"] + f_c + result["right_lower_roller_force_y"]
         + result["entry_guide_force"] + result["exit_guide_force"])
    scale = np.maximum(np.abs(f_d), np.abs(f_c))[1:]
    assert np.all(np.abs(x - f_d)[1:] <= 1e-3 * scale) and np.all(np.abs(y)[1:] <= 1e-3 * scale)
    # Drawing: the strip pulls on the rollers, F_C pushes the upper roller up.
    assert np.all(f_c[result["time"] > 0.05] > 0) and f_d[-1] > 0
    # Every roller wears.
    wear, roller, _ = dbs.stations()
    final = np.array([result[n][-1] for n in wear])
    assert all(final[roller == r].max() > 0 for r in (1, 2, 3))
    assert len(dbs.snapshot_rows(result)) == 5


def test_cutting_report_run_converges_through_fmpy_without_inverting_an_element(tmp_path):
    # The report's whole cutting run with the FMU's defaults (0.1 mm of punch travel in 100 steps),
    # through the example script. Every step converged and no element inverted (det F > 0 at every
    # Gauss point); the symmetry planes carry x forces only, so the punch's force comes out at the
    # die within the 0.1 % (Newton stops at 1e-6 of the force scale).
    import cutting_fmpy as cut
    result = cut.simulate()
    assert result["converged"].all()
    assert abs(result["punch_travel"][-1] - 1e-4) < 1e-12 and len(result) == 102
    f = result["pulling_reaction"]
    assert np.all(np.abs(f + result["lower_tool_force_y"])[1:] <= 1e-3 * f[1:])
    assert np.all(result["min_jacobian_ratio"] > 0.0)
    # Strain hardening outweighs the thinning ligament over most of the stroke: the force grows to
    # 0.075 mm of travel (it peaks near 0.09 mm, measured).
    assert np.all(np.diff(f[1:77]) > 0.0)
    # Against the shear estimate k (t - travel): at 0.1 mm the model gives 18 % more (bench -- cutting,
    # docs/cutting.md: the shear band is not pure shear, the tools also bend and compress the sheet).
    # 1.0 to 1.3 is the bracket of that explanation, not a fit.
    ratio = f[-1] / cut.shear_estimate(result)[-1]
    assert 1.0 < ratio < 1.3, ratio
    # Both tools wear, the same by the rig's point symmetry, most within 0.1 mm of the edge (the
    # issue; measured: 2 µm from the edge's middle, on its arc).
    tools = cut.stations()
    punch = np.array([result[n][-1] for n in tools["punch"][0]])
    die = np.array([result[n][-1] for n in tools["die"][0]])
    assert punch.max() > 0.0 and np.allclose(punch, die, rtol=0.0, atol=1e-6 * punch.max())
    assert abs(tools["punch"][1][np.argmax(punch)]) < 1e-4


def test_tool_life_sweep_on_a_local_cluster_matches_the_cases_run_one_by_one():
    # Issue: 4 cases on a LocalCluster with 2 workers give the table of the same cases run one
    # by one without Dask (two short strokes of 1.5 mm on the same die keep the test quick; the
    # FMU is deterministic, so the values are equal, not just close). With mu(alpha) slope 0 and
    # no geometry update the second stroke wears like the first: the largest wear after two
    # strokes is twice the last stroke's wear (1e-9, as tests/strokes.rs).
    from distributed import Client, LocalCluster
    import tool_life_sweep as tls
    case_list = tls.cases([1200.0, 1507.7], [0.078, 0.1], [0.0], None)
    strokes = dict(max_strokes=2, per_simulated=1)
    with Client(LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)) as client:
        parallel = tls.sweep(case_list, 1e-5, 0.1, client, **strokes)
    serial = tls.sweep(case_list, 1e-5, 0.1, **strokes)
    assert len(parallel) == 4
    for a, b in zip(parallel, serial):
        for k in tls.COLUMNS:
            assert a[k] == b[k], (k, a, b)
    for r in serial:
        assert r["simulated_strokes"] == 2 and r["strokes_done"] == 2 and not r["reached"], r
        assert abs(2 * r["last_stroke_wear_per_stroke_m"] - r["max_die_wear_m"]) <= 1e-9 * r["max_die_wear_m"], r
        assert math.isfinite(r["strokes_to_wear_limit"]) and r["strokes_to_wear_limit"] > 2, r


def test_bending_under_tension_hopeless_step_returns_discard_and_keeps_the_state():
    # The report's penalty, 1e21 Pa/m: a step cannot converge (its increments converge ever
    # smaller until the step's iteration budget is spent).
    # fmi2DoStep must return fmi2Discard with a logged reason and leave the instance as it was,
    # so that a master can restore, change the step and go on.
    from ctypes import byref
    from fmpy import extract, read_model_description
    from fmpy.fmi1 import FMICallException
    from fmpy.fmi2 import FMU2Slave, fmi2CallbackFunctions, fmi2CallbackLoggerTYPE
    from fmpy.fmi2 import defaultCallbacks, printLogMessage
    from fmpy.logging import addLoggerProxy

    md = read_model_description(BUT)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    messages = []
    callbacks = fmi2CallbackFunctions()
    callbacks.logger = fmi2CallbackLoggerTYPE(lambda env, name, status, category, message: messages.append((status, message.decode())))
    callbacks.allocateMemory = defaultCallbacks.allocateMemory
    callbacks.freeMemory = defaultCallbacks.freeMemory
    addLoggerProxy(byref(callbacks))
    # fmpy's proxy keeps the last logger it was given in a C global, which every FMU on fmpy's
    # default callbacks calls afterwards: keep ours alive, and hand the proxy fmpy's printer back
    # at the end (a later test's logged discard otherwise called a freed ctypes thunk: segfault).
    _KEEP_ALIVE.append(callbacks)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(BUT), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="but")
    fmu.instantiate(callbacks=callbacks, loggingOn=True)
    fmu.setReal([vr["penalty_normal"]], [1e21])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    t, h = 0.0, 0.01
    # Node to segment fails on the first step of pull, mortar (the default) already on the
    # blank holder force: the contract is checked on the first step that fails.
    for bhf, pull in ((753.85, 0.0), (1507.7, 0.0), (1507.7, 1e-4)):
        fmu.setReal([vr["blank_holder_force"], vr["tool_displacement"]], [bhf, pull])
        before = fmu.serializeFMUstate(fmu.getFMUstate())
        try:
            fmu.doStep(t, h)
        except FMICallException as failure:
            assert failure.status == 2  # fmi2Discard
            break
        t += h
    else:
        pytest.fail("every step converged")
    assert any(status == 2 and ("times in a row" in m or "failed attempts included" in m) for status, m in messages), messages[-3:]
    assert fmu.serializeFMUstate(fmu.getFMUstate()) == before
    fmu.terminate()
    fmu.freeInstance()
    restore = fmi2CallbackFunctions()
    restore.logger = fmi2CallbackLoggerTYPE(printLogMessage)
    addLoggerProxy(byref(restore))
    _KEEP_ALIVE.append(restore)


def test_fmpy_simulate_stops_at_a_step_that_cannot_succeed_instead_of_retrying_it():
    # fmpy's simulate retries a discarded step as it was unless the FMU says fmi2Terminated.
    # The sliding block limited to 2 increments of 0.01 s per step cannot do a step of 0.1 s
    # once the load moves: the second identical attempt makes the FMU ask to terminate, and
    # fmpy returns the result up to the last successful time (before: it never returned).
    result = simulate_fmu(SLIDING_BLOCK, start_time=0.0, stop_time=2.0, output_interval=0.1, input=load_program(),
                          start_values={"max_increment": 0.01, "max_increments_per_step": 2}, output=["normal_force"])
    assert result["time"][-1] < 2.0 and result["time"][-1] == pytest.approx(0.1), result["time"]


def test_bending_under_tension_second_stroke_through_fmi2_set_integer_wears_the_worn_die_again():
    # The stroke input through the C ABI (fmi2SetInteger on an Integer input) and fmpy: two short
    # strokes (the blank holder force, then 0.5 mm of pull) on the same die. The second starts
    # on a new strip from zero pull, and the die ends with the wear of both (each stroke's wear
    # alone is in wear_depth_last_stroke once the next one has begun).
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    md = read_model_description(BUT)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=extract(BUT), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="strokes")
    fmu.instantiate()
    fmu.setReal([vr["mu_a1"]], [0.0])
    fmu.setupExperiment(startTime=0.0)
    fmu.enterInitializationMode()
    fmu.exitInitializationMode()
    t, h = 0.0, 0.01
    wear = [vr[f"wear_depth[{i}]"] for i in range(1, 31)]
    last = [vr[f"wear_depth_last_stroke[{i}]"] for i in range(1, 31)]
    after, pulls = [], []
    for stroke in range(3):
        fmu.setInteger([vr["stroke"]], [stroke])
        pull = []
        for k in range(1, 8):
            fmu.setReal([vr["blank_holder_force"]], [1507.7 * min(k / 2.0, 1.0)])
            fmu.setReal([vr["tool_displacement"]], [1e-4 * max(k - 2, 0)])
            fmu.doStep(t, h)
            t += h
            pull.append(fmu.getReal([vr["pulling_reaction"]])[0])
        after.append(np.array(fmu.getReal(wear)))
        pulls.append(np.array(pull))
    assert fmu.getInteger([vr["strokes_done"]]) == [2]
    # A new strip each stroke: the pulling force repeats step by step (slope 0), from the
    # unloaded start; a strip left bent and stretched by the last stroke would not.
    for p in pulls[1:]:
        assert np.abs(p - pulls[0]).max() <= 1e-6 * np.abs(pulls[0]).max(), (p, pulls[0])
    one = after[0]
    assert one.max() > 0.0
    # mu(alpha) slope 0: every stroke wears like the first (1e-9 of the largest, the bound).
    for n, w in enumerate(after, start=1):
        assert np.abs(w - n * one).max() <= 1e-9 * n * one.max(), (n, w, one)
    assert np.abs(np.array(fmu.getReal(last)) - one).max() <= 1e-9 * one.max()
    fmu.terminate()
    fmu.freeInstance()
