"""The press line: a crank press (CrankPress.fmu) drives the bending-under-tension wear FMU
(BendingUnderTension.fmu) stroke after stroke, the pulling reaction springs the press frame, and
a tool-life model (ToolLife.fmu) turns the die wear per stroke into the strokes left to a 10 um
wear limit. The same system runs with fmpy's SSP master (SystemStructure.ssd packed with the
FMUs into OUTDIR/press_line.ssp) or with libcosim (OspSystemStructure.xml).

    python examples/press_line/press_line.py --master fmpy|libcosim OUTDIR [--strokes N]

writes OUTDIR/press_line_<master>.csv (one row per communication point, at the end of each step)
and OUTDIR/press_line_<master>.png. Run ./build_fmu.sh first: the FMUs come from dist/.
"""
import argparse
import csv
import os
import sys
import zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
FMUS = ["CrankPress.fmu", "BendingUnderTension.fmu", "ToolLife.fmu"]
# The communication step of both masters (OspSystemStructure.xml's BaseStepSize): 128 steps per
# revolution of the press at its default 60 strokes per minute. A power of two, so that fmpy's
# clock (t += h) and libcosim's (integer nanoseconds) hit the same doubles exactly: with a step
# of 0.01 s they differ by round-off (1e-14 s), and that alone moves the BUT's pulling reaction
# by 3e-5 through a different sequence of internal increments.
STEP = 1.0 / 128.0
STROKE_PERIOD = 1.0
# CSV column: (component, variable).
COLUMNS = {
    "tool_displacement": ("press", "tool_displacement"),
    "pulling_reaction": ("forming", "pulling_reaction"),
    "max_wear_depth": ("forming", "max_wear_depth"),
    "strokes_done": ("forming", "strokes_done"),
    "predicted_tool_life": ("tool_life", "predicted_tool_life"),
    "wear_per_stroke": ("tool_life", "wear_per_stroke"),
    "remaining_strokes": ("tool_life", "remaining_strokes"),
    "ram_position": ("press", "ram_position"),
    "frame_deflection": ("press", "frame_deflection"),
    "blank_holder_force": ("press", "blank_holder_force"),
    "stroke": ("press", "stroke"),
    "mu_avg": ("forming", "mu_avg"),
}


def steps_for(strokes):
    """Communication steps for `strokes` finished strokes: the press starts stroke N at N
    periods, the wear FMU counts it done one step later and the tool-life model sees it one step
    after that."""
    return round(strokes * STROKE_PERIOD / STEP) + 2


def check_fmus():
    missing = [f for f in FMUS if not os.path.exists(os.path.join(ROOT, "dist", f))]
    if missing:
        sys.exit(f"press_line: {', '.join(missing)} not in dist/: run ./build_fmu.sh first")


def pack_ssp(outdir):
    dist = os.path.join(ROOT, "dist")
    check_fmus()
    path = os.path.join(outdir, "press_line.ssp")
    with zipfile.ZipFile(path, "w", zipfile.ZIP_DEFLATED) as z:
        z.write(os.path.join(HERE, "SystemStructure.ssd"), "SystemStructure.ssd")
        for f in FMUS:
            z.write(os.path.join(dist, f), f"resources/{f}")
    return path


def run_fmpy(outdir, n_steps):
    from fmpy.ssp.simulation import simulate_ssp

    ssp = pack_ssp(outdir)
    # simulate_ssp advances its clock by adding the step; half a step short of n steps is
    # exactly n steps whatever the round-off.
    result = simulate_ssp(ssp, start_time=0.0, stop_time=(n_steps - 0.5) * STEP, step_size=STEP)
    if len(result) != n_steps:
        raise RuntimeError(f"fmpy ran {len(result)} steps, expected {n_steps}")
    rows = []
    for r in result:
        # fmpy labels each row with the step's start; its values are those after the step.
        row = {"time": float(r["time"]) + STEP}
        for name, (comp, var) in COLUMNS.items():
            row[name] = r[f"{comp}.{var}"].item()
        rows.append(row)
    return rows


def run_libcosim(n_steps):
    from libcosimpy.CosimEnums import CosimVariableType
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy._internal import get_last_error_message

    check_fmus()
    log_output_level(CosimLogLevel.WARNING)
    ex = CosimExecution.from_osp_config_file(os.path.join(HERE, "OspSystemStructure.xml"))
    # Slave indices are libcosim's, not the file's order: look them up by name.
    index = {s.name.decode(): s.index for s in ex.slave_infos()}
    refs = {n: {v.name.decode(): (v.reference, CosimVariableType(v.type)) for v in ex.slave_variables(i)} for n, i in index.items()}
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer)
    readers = {CosimVariableType.REAL: observer.last_real_values, CosimVariableType.INTEGER: observer.last_integer_values}
    rows = []
    ns = 1_000_000_000
    for _ in range(n_steps):
        if not ex.step():
            raise RuntimeError(f"libcosim step failed at t = {ex.status().current_time / ns} s: {get_last_error_message()}")
        row = {"time": ex.status().current_time / ns}
        for name, (comp, var) in COLUMNS.items():
            ref, ty = refs[comp][var]
            row[name] = readers[ty](index[comp], [ref])[0]
        rows.append(row)
    return rows


def write_csv(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["time", *COLUMNS])
        w.writeheader()
        for r in rows:
            w.writerow({k: repr(v) if isinstance(v, float) else v for k, v in r.items()})


def plot(rows, path, master):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    strokes = [r["time"] / STROKE_PERIOD for r in rows]
    fig, ax = plt.subplots(3, 1, figsize=(8, 9), sharex=True)
    ax[0].plot(strokes, [r["pulling_reaction"] for r in rows], label="pulling reaction F2 [N]")
    ax[0].set_ylabel("force [N]")
    twin = ax[0].twinx()
    twin.plot(strokes, [1e3 * r["tool_displacement"] for r in rows], color="tab:orange", label="tool displacement [mm]")
    # Tool displacement plus the frame's deflection: where the tool would be on a rigid frame.
    twin.plot(strokes, [1e3 * (r["tool_displacement"] + r["frame_deflection"]) for r in rows], color="tab:gray", lw=0.8, ls="--",
              label="ram travel past contact [mm]")
    twin.set_ylabel("displacement [mm]")
    ax[0].legend(loc="upper left")
    twin.legend(loc="upper right")
    ax[1].plot(strokes, [1e6 * r["max_wear_depth"] for r in rows], color="tab:red")
    ax[1].set_ylabel("largest die wear [um]")
    ax[2].plot(strokes, [r["predicted_tool_life"] for r in rows], color="tab:green", marker=".", markevery=[i for i in range(1, len(rows)) if rows[i]["strokes_done"] != rows[i - 1]["strokes_done"]])
    ax[2].set_ylabel("predicted tool life\n[strokes to 10 um]")
    ax[2].set_xlabel("time / stroke period (the press's strokes)")
    fig.suptitle(f"Press line ({master}): crank press, BUT wear FMU, tool-life model")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def run(master, outdir, strokes):
    os.makedirs(outdir, exist_ok=True)
    n = steps_for(strokes)
    rows = run_fmpy(outdir, n) if master == "fmpy" else run_libcosim(n)
    write_csv(rows, os.path.join(outdir, f"press_line_{master}.csv"))
    plot(rows, os.path.join(outdir, f"press_line_{master}.png"), master)
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--master", choices=["fmpy", "libcosim"], required=True)
    ap.add_argument("--strokes", type=int, default=4, help="press strokes to run (default 4)")
    ap.add_argument("outdir")
    a = ap.parse_args()
    rows = run(a.master, a.outdir, a.strokes)
    last = rows[-1]
    print(f"{a.master}: {len(rows)} steps, strokes done {last['strokes_done']}, largest die wear {last['max_wear_depth']:.4g} m, "
          f"wear per stroke {last['wear_per_stroke']:.4g} m, predicted tool life {last['predicted_tool_life']:.1f} strokes")


if __name__ == "__main__":
    main()
