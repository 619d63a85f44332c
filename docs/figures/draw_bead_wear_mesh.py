"""The upper roller's wear map under two mesh halvings, the strip's surfaces as chords and as
Hermite curves (docs/draw_bead.md, "Wear under two mesh halvings").

    python docs/figures/draw_bead_wear_mesh.py [SURFACE:H:FILE.csv ...]

Each FILE.csv is what `bench -- dbs [chords] [layers=.. h=..] wear_csv=FILE.csv` writes; given
any, the upper roller's worn nodes of all of them are gathered into draw_bead_wear_mesh.csv
next to this script. The plot draw_bead_wear_mesh.png is drawn from that file.
"""
import csv
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

HERE = Path(__file__).resolve().parent
TABLE = HERE / "draw_bead_wear_mesh.csv"


def gather(specs):
    rows = []
    for spec in specs:
        surface, h, path = spec.split(":", 2)
        with open(path) as f:
            for r in csv.DictReader(f):
                if r["roller"] == "upper" and float(r["wear_measure_n_per_mm"]) > 0.0:
                    rows.append((surface, h, r["angle_deg"], r["wear_measure_n_per_mm"]))
    with open(TABLE, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["surface", "element_mm", "angle_deg", "wear_measure_n_per_mm"])
        w.writerows(rows)


def plot():
    series = {}
    with open(TABLE) as f:
        for r in csv.DictReader(f):
            series.setdefault((r["surface"], float(r["element_mm"])), []).append((float(r["angle_deg"]), float(r["wear_measure_n_per_mm"])))
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for ax, surface in zip(axes, ("chords", "hermite")):
        for (s, h), points in sorted(series.items(), key=lambda kv: -kv[0][1]):
            if s != surface:
                continue
            points.sort()
            ax.plot([p[0] for p in points], [p[1] for p in points], label=f"{h} mm elements", lw=1)
        ax.set_title(f"strip surface as {'chords' if surface == 'chords' else 'Hermite curves'}")
        ax.set_xlabel("angle on the upper roller [deg]")
        ax.grid(alpha=0.3)
        ax.legend()
    axes[0].set_ylabel("wear measure at 20 mm of draw [N/mm]")
    fig.suptitle("DBS upper roller, node to segment, three meshes")
    fig.tight_layout()
    fig.savefig(HERE / "draw_bead_wear_mesh.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) > 1:
        gather(sys.argv[1:])
    plot()
