"""Simulates dist/Cutting.fmu in fmpy with the report's load program (0.1 mm of punch travel in 100
steps on [0, 1] s) and writes:
  cutting_fmpy.csv          punch force, lateral force, die force, mu_avg, shear-zone strain, ... per step
  cutting_wear.csv          wear of the punch and of the die against the distance from their edges
  cutting_fmpy.png          punch force against travel, with the shear estimate k (t - travel)
  cutting_wear.png          the two tools' wear near their edges at the end

The deformed mesh of the cutting zone is what `wearsim run cutting` draws (out/cutting/deformed_mesh.png):
an FMU's outputs are scalars, not meshes.

Usage: cutting_fmpy.py [OUT_DIR] [--stop-time T]
"""

import argparse
import math
import os

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from fmpy import read_model_description, simulate_fmu
from fmpy.util import write_csv

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
FMU = os.path.join(ROOT, "dist", "Cutting.fmu")
STEP = 0.01  # s: 1 µm of punch travel per step
# fmpy sets the inputs at the start of a step, so the response lags the load program by one step:
# the 100 steps of travel end at 1.01 s.
STOP = 1.01
THICKNESS = 0.5e-3  # m, resources/cutting.json
SCALARS = ["tool_displacement", "punch_travel", "pulling_reaction", "punch_lateral_force", "lower_tool_force_x", "lower_tool_force_y",
           "mu_avg", "shear_zone_plastic_strain", "min_jacobian_ratio", "max_wear_depth", "max_penetration", "converged",
           "increments", "newton_iterations"]


def load_program():
    data = np.genfromtxt(os.path.join(HERE, "cutting_load_program.csv"), delimiter=",", names=True)
    return np.array([tuple(r) for r in data], dtype=[(n, np.float64) for n in data.dtype.names])


def start_values():
    md = read_model_description(FMU)
    return {v.name: float(v.start) for v in md.modelVariables if v.start is not None and v.type in ("Real", "Integer")}


def stations():
    """Per tool: its wear output names and the stations' distance from the edge [m]."""
    start = start_values()
    tools = {}
    for tool, wear, station in (("punch", "wear_depth", "wear_station_s"), ("die", "lower_tool_wear_depth", "lower_tool_station_s")):
        n = len([k for k in start if k.startswith(station + "[")])
        tools[tool] = ([f"{wear}[{i}]" for i in range(1, n + 1)], np.array([start[f"{station}[{i}]"] for i in range(1, n + 1)]))
    return tools


def shear_estimate(result):
    """k (t - travel) times the width [N], k = sigma_y(eps_p) / sqrt 3 at the shear zone's mean
    plastic strain (the report's hardening law, sigma_y = 536 (0.0033 + eps_p)^0.21 MPa)."""
    width = start_values()["width"]
    sigma_y = 536e6 * (0.0033 + result["shear_zone_plastic_strain"]) ** 0.21
    return sigma_y / math.sqrt(3.0) * (THICKNESS - result["punch_travel"]) * width


def simulate(stop_time=STOP, output_interval=STEP, start_values=None):
    wear = [n for names, _ in stations().values() for n in names]
    return simulate_fmu(FMU, start_time=0.0, stop_time=stop_time, output_interval=output_interval, input=load_program(),
                        start_values=start_values or {}, output=SCALARS + wear)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("out", nargs="?", default=os.path.join(ROOT, "out"))
    parser.add_argument("--stop-time", type=float, default=STOP)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    result = simulate(stop_time=args.stop_time)
    write_csv(os.path.join(args.out, "cutting_fmpy.csv"), result[[n for n in result.dtype.names if "wear_depth[" not in n]])

    travel = 1e3 * result["punch_travel"]
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(travel, result["pulling_reaction"], label="punch force")
    ax.plot(travel[1:], shear_estimate(result)[1:], "--", label="shear estimate k (t - travel)")
    ax.plot(travel, -result["punch_lateral_force"], label="lateral force (pushing the tools apart)")
    ax.set_xlabel("punch travel [mm]")
    ax.set_ylabel("force [N] (width 1 mm)")
    ax.set_title("Cutting.fmu in fmpy (report 3.4)")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "cutting_fmpy.png"), dpi=100)

    tools = stations()
    with open(os.path.join(args.out, "cutting_wear.csv"), "w") as f:
        f.write("tool,distance_from_edge_m,wear_depth_m\n")
        for tool, (names, s) in tools.items():
            for name, d in zip(names, s):
                f.write(f"{tool},{d:.9g},{result[name][-1]:.9g}\n")
    fig, ax = plt.subplots(figsize=(7, 4))
    for tool, (names, s) in tools.items():
        near = s > -0.4e-3
        ax.plot(1e3 * s[near], [1e9 * result[n][-1] for n, m in zip(names, near) if m], "o-", ms=2, label=tool)
    ax.axvline(0.0, color="grey", lw=0.5)
    ax.set_xlabel("distance from the cutting edge [mm] (negative: face, positive: flank)")
    ax.set_ylabel("wear depth [nm] (default K_over_H: dry tool steel)")
    ax.set_title(f"Tool wear after {travel[-1]:.3f} mm of travel")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.out, "cutting_wear.png"), dpi=100)
    print(f"punch force {result['pulling_reaction'][-1]:.2f} N at {travel[-1]:.3f} mm of travel "
          f"(shear estimate {shear_estimate(result)[-1]:.2f} N); wrote {args.out}")


if __name__ == "__main__":
    main()
