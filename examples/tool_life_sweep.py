"""Tool-life study with the BendingUnderTension FMU, in parallel with Dask distributed.

Every case (blank holder force x mu0 x friction softening slope mu_a1) runs strokes of the
report's load program (the 30 mm pull, or up to --stop-time) on the same die through fmpy on a
Dask worker: the FMU's `stroke` input starts a new strip for each, on the worn die, with the
die's wear and its frictional work alpha (so mu(alpha)) carried over, and optionally
(--update-geometry) the die's surface moved inward by its wear. Each simulated stroke stands
for --strokes-per-simulated-stroke press strokes. The case stops when the largest die wear
reaches --wear-limit, or after --max-strokes simulated strokes; the table has the strokes done,
the largest die wear and where, and the strokes to the wear limit: counted where it was
reached, else extrapolated from the last simulated stroke's wear rate (column `reached`).

K_over_H (Archard's K over the hardness) is the FMU's default unless --k-over-h is given:
1.56e-14 1/Pa, Archard's dry wear constant of hardened tool steel over its hardness, the upper
end for a die (docs/conventions.md gives the source and the range down to lubricated wear).

Usage:
  tool_life_sweep.py [OUT_DIR] [--bhf 1200,1507.7] [--mu0 0.078,0.1] [--mu-a1 -6.66e-10,-2e-9]
                     [--wear-limit 1e-5] [--max-strokes 4] [--strokes-per-simulated-stroke 40]
                     [--update-geometry] [--workers 2] [--scheduler ADDRESS] [--stop-time 1.05]
Without --scheduler a LocalCluster with --workers single-threaded worker processes is started;
with it, an existing Dask cluster is used (the FMU path must be valid on its workers).
"""

import argparse
import csv
import itertools
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
FMU = os.path.join(ROOT, "dist", "BendingUnderTension.fmu")
LOAD_PROGRAM = os.path.join(HERE, "bending_under_tension_load_program.csv")
COLUMNS = ["blank_holder_force", "mu0", "mu_a1", "k_over_h", "pull_mm", "pulling_reaction_N", "simulated_strokes",
           "strokes_done", "max_die_wear_m", "wear_position_s_mm", "last_stroke_wear_per_stroke_m", "reached",
           "strokes_to_wear_limit"]
STEP = 1.0 / 300.0


def cases(bhf, mu0, mu_a1, k_over_h):
    return [dict(blank_holder_force=f, mu0=m, mu_a1=a, k_over_h=k_over_h) for f, m, a in itertools.product(bhf, mu0, mu_a1)]


def run_case(case, wear_limit, stop_time=1.05, fmu=FMU, load_program=LOAD_PROGRAM, max_strokes=4, per_simulated=40,
             update_geometry=False, threads=1):
    """Strokes of one case on one die; returns its table row. Runs in a Dask worker or locally.

    threads: the FMU's kernel threads (its `threads` parameter; 0 for all cores). One by default,
    since each single-threaded worker runs one case; the answers do not depend on it."""
    from fmpy import extract, read_model_description
    from fmpy.fmi2 import FMU2Slave

    data = np.genfromtxt(load_program, delimiter=",", names=True)
    # The load program's blank holder force is scaled to the case's.
    force = data["blank_holder_force"] * case["blank_holder_force"] / data["blank_holder_force"].max()
    md = read_model_description(fmu)
    vr = {v.name: v.valueReference for v in md.modelVariables}
    start = {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type in ("Real", "Integer")}
    stations = sorted((n for n in start if n.startswith("wear_station_s[")), key=lambda n: int(n[15:-1]))
    wear_refs = [vr[n.replace("wear_station_s", "wear_depth")] for n in stations]
    slave = FMU2Slave(guid=md.guid, unzipDirectory=extract(fmu), modelIdentifier=md.coSimulation.modelIdentifier, instanceName="tool_life")
    slave.instantiate()
    params = {"mu0": case["mu0"], "mu_a1": case["mu_a1"], "strokes_per_simulated_stroke": per_simulated, "threads": threads}
    if case["k_over_h"] is not None:
        params["K_over_H"] = case["k_over_h"]
    for name, value in params.items():
        (slave.setInteger if name in ("strokes_per_simulated_stroke", "threads") else slave.setReal)([vr[name]], [value])
    slave.setBoolean([vr["update_tool_geometry"]], [update_geometry])
    slave.setupExperiment(startTime=0.0)
    slave.enterInitializationMode()
    slave.exitInitializationMode()
    steps = int(round(stop_time / STEP))
    t, wear, before, pull, reaction, simulated = 0.0, np.zeros(len(wear_refs)), 0.0, 0.0, 0.0, 0
    for stroke in range(max_strokes):
        before = float(wear.max())
        slave.setInteger([vr["stroke"]], [stroke])
        for k in range(1, steps + 1):
            # The inputs are the end-of-step targets of the program (the FMU interpolates across the step).
            slave.setReal([vr["tool_displacement"], vr["blank_holder_force"]],
                          [float(np.interp(k * STEP, data["time"], data["tool_displacement"])), float(np.interp(k * STEP, data["time"], force))])
            slave.doStep(t, STEP)
            t += STEP
        simulated += 1
        pull, reaction = slave.getReal([vr["tool_displacement"], vr["pulling_reaction"]])
        wear = np.array(slave.getReal(wear_refs))
        if wear.max() >= wear_limit:
            break
    slave.terminate()
    slave.freeInstance()
    done = simulated * per_simulated
    largest = float(wear.max())
    # The last simulated stroke's increase of the largest wear, per press stroke.
    rate = (largest - before) / per_simulated
    reached = largest >= wear_limit
    if reached:
        # Within the last simulated stroke, counted as linear in its press strokes.
        to_limit = done - per_simulated + (wear_limit - before) / rate
    else:
        to_limit = done + (wear_limit - largest) / rate if rate > 0 else float("inf")
    k_max = int(np.argmax(wear))
    k_over_h = start["K_over_H"] if case["k_over_h"] is None else case["k_over_h"]
    return dict(case, k_over_h=k_over_h, pull_mm=1e3 * pull, pulling_reaction_N=reaction, simulated_strokes=simulated,
                strokes_done=done, max_die_wear_m=largest, wear_position_s_mm=1e3 * start[stations[k_max]],
                last_stroke_wear_per_stroke_m=rate, reached=reached, strokes_to_wear_limit=to_limit)


def sweep(case_list, wear_limit, stop_time=1.05, client=None, **strokes):
    """Rows in case order: on `client` (a dask.distributed Client) if given, else one by one.
    `strokes`: max_strokes, per_simulated, update_geometry of `run_case`."""
    if client is None:
        return [run_case(c, wear_limit, stop_time, **strokes) for c in case_list]
    futures = client.map(run_case, case_list, wear_limit=wear_limit, stop_time=stop_time, pure=False, **strokes)
    return client.gather(futures)


def write_table(rows, path):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: r[k] for k in COLUMNS})


def plot(rows, path, wear_limit):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4))
    for (m, a), group in itertools.groupby(sorted(rows, key=lambda r: (r["mu0"], r["mu_a1"], r["blank_holder_force"])), key=lambda r: (r["mu0"], r["mu_a1"])):
        group = list(group)
        ax.plot([r["blank_holder_force"] for r in group], [r["strokes_to_wear_limit"] for r in group], "o-", label=f"mu0 = {m}, mu_a1 = {a:g}")
    ax.set_xlabel("blank holder force [N]")
    ax.set_ylabel(f"strokes to {wear_limit * 1e6:g} um die wear")
    ax.set_yscale("log")
    ax.legend(fontsize=8)
    ax.set_title("BendingUnderTension: die life")
    fig.tight_layout()
    fig.savefig(path, dpi=100)


def floats(text):
    return [float(v) for v in text.split(",")]


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out", nargs="?", default=os.path.join(ROOT, "out"))
    p.add_argument("--bhf", type=floats, default=[1200.0, 1507.7], help="blank holder forces [N]")
    p.add_argument("--mu0", type=floats, default=[0.078, 0.1])
    p.add_argument("--mu-a1", type=floats, default=[-6.66e-10], help="mu(alpha) slopes [m/N]")
    p.add_argument("--k-over-h", type=float, default=None, help="Archard K/H [1/Pa] (default: the FMU's)")
    p.add_argument("--wear-limit", type=float, default=1e-5, help="die wear limit [m]")
    p.add_argument("--stop-time", type=float, default=1.05, help="1.05 s is the whole 30 mm stroke")
    p.add_argument("--max-strokes", type=int, default=4, help="simulated strokes per case at most")
    p.add_argument("--strokes-per-simulated-stroke", type=int, default=40, help="press strokes each simulated stroke stands for")
    p.add_argument("--update-geometry", action="store_true", help="move the die's surface inward by its wear between strokes")
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--scheduler", help="address of an existing Dask scheduler (default: a LocalCluster)")
    args = p.parse_args()
    from distributed import Client, LocalCluster

    case_list = cases(args.bhf, args.mu0, args.mu_a1, args.k_over_h)
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        client = Client(LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True, dashboard_address=None))
    with client:
        rows = sweep(case_list, args.wear_limit, args.stop_time, client, max_strokes=args.max_strokes,
                     per_simulated=args.strokes_per_simulated_stroke, update_geometry=args.update_geometry)
    os.makedirs(args.out, exist_ok=True)
    table = os.path.join(args.out, "tool_life_sweep.csv")
    write_table(rows, table)
    png = os.path.join(args.out, "tool_life_sweep.png")
    plot(rows, png, args.wear_limit)
    print(f"wrote {table} and {png} ({len(rows)} cases)")


if __name__ == "__main__":
    main()
