"""Simulates dist/SlidingBlock.fmu in fmpy with the report's load program and writes a CSV and
a PNG plot of the pulling reaction and the average friction coefficient."""

import os
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from fmpy import simulate_fmu
from fmpy.util import write_csv

here = os.path.dirname(os.path.abspath(__file__))
root = os.path.dirname(here)
out = sys.argv[1] if len(sys.argv) > 1 else os.path.join(root, "out")
os.makedirs(out, exist_ok=True)
data = np.genfromtxt(os.path.join(here, "sliding_block_load_program.csv"), delimiter=",", names=True)
signals = np.array([tuple(r) for r in data], dtype=[(n, np.float64) for n in data.dtype.names])
result = simulate_fmu(os.path.join(root, "dist", "SlidingBlock.fmu"), stop_time=2.0, output_interval=0.05, input=signals,
                      output=["tool_displacement", "pulling_reaction", "mu_avg", "normal_force", "max_wear_depth"])
csv = os.path.join(out, "sliding_block_fmpy.csv")
write_csv(csv, result)
fig, (a, b) = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
sliding = result["time"] >= 1.0
a.plot(1e3 * result["tool_displacement"][sliding], result["pulling_reaction"][sliding])
a.set_ylabel("pulling reaction [N]")
b.plot(1e3 * result["tool_displacement"][sliding], result["mu_avg"][sliding])
b.set_ylabel("mu_avg [-]")
b.set_xlabel("tool displacement [mm]")
a.set_title("SlidingBlock.fmu in fmpy (report 3.1)")
png = os.path.join(out, "sliding_block_fmpy.png")
fig.tight_layout()
fig.savefig(png, dpi=100)
print(f"wrote {csv} and {png}")
