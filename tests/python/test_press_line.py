"""The press line (examples/press_line/): the crank press, the BUT wear FMU and the tool-life model
connected by SystemStructure.ssd (fmpy's simulate_ssp) and by OspSystemStructure.xml (libcosim).
Both masters are fixed-step Jacobi schemes that hand the outputs of one communication point to the
inputs of the next, and every connected output is 0 at t = 0, so the two runs are the same
computation up to the round-off of their clocks (fmpy adds the step, libcosim counts
nanoseconds): the issue's 1e-6 on the forces bounds that round-off through the Newton solves."""
import csv
import os
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "examples", "press_line"))
import press_line  # noqa: E402

# The module's fixture runs both masters once: its tests share one xdist worker (test.sh runs
# pytest with --dist loadgroup, which spreads every other test on its own).
pytestmark = pytest.mark.xdist_group("press_line")

STROKES = 3
# Press defaults (resources/crank_press.json) and the tool-life model's wear limit.
DRAW_DEPTH, FRAME_STIFFNESS, WEAR_LIMIT = 0.002, 1e7, 1e-5


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    out = tmp_path_factory.mktemp("press_line")
    return {m: press_line.run(m, str(out), STROKES) for m in ("fmpy", "libcosim")}, out


def test_press_line_fmpy_ssp_and_libcosim_give_the_same_forces_wear_and_tool_life(runs):
    rows, out = runs
    a, b = rows["fmpy"], rows["libcosim"]
    assert len(a) == len(b) == press_line.steps_for(STROKES)
    for ra, rb in zip(a, b):
        assert abs(ra["time"] - rb["time"]) < 1e-12
        for name in ("pulling_reaction", "blank_holder_force", "tool_displacement", "max_wear_depth", "predicted_tool_life"):
            x, y = ra[name], rb[name]
            assert abs(x - y) <= 1e-6 * max(abs(x), abs(y)) + 1e-300, (ra["time"], name, x, y)
        for name in ("strokes_done", "stroke"):
            assert ra[name] == rb[name], (ra["time"], name)
    for m in ("fmpy", "libcosim"):
        with open(out / f"press_line_{m}.csv") as f:
            header = next(csv.reader(f))
        assert header[:6] == ["time", "tool_displacement", "pulling_reaction", "max_wear_depth", "strokes_done", "predicted_tool_life"]
        assert (out / f"press_line_{m}.png").stat().st_size > 10_000


def test_press_line_frame_sags_by_the_last_force_over_its_stiffness_and_the_tool_life_follows_the_wear_per_stroke(runs):
    rows = runs[0]["fmpy"]
    assert rows[-1]["strokes_done"] == STROKES
    # On the return stroke the tool holds the draw depth less the sag under the force of the
    # communication point where the ram passed bottom dead centre (CrankPress, explicit coupling).
    held = [k for k in range(1, len(rows)) if rows[k]["ram_position"] < rows[k - 1]["ram_position"] and rows[k]["tool_displacement"] > 0]
    assert len(held) > 30 * STROKES
    for k in held:
        first = k
        while rows[first - 1]["tool_displacement"] == rows[k]["tool_displacement"]:
            first -= 1
        force = rows[first - 1]["pulling_reaction"]
        assert force > 250.0
        assert abs(rows[k]["tool_displacement"] - (DRAW_DEPTH - force / FRAME_STIFFNESS)) < 1e-15
    # Wear per stroke: the largest die wear added between two stroke changes of the wear FMU,
    # read by the tool-life model one step later; the predicted life extrapolates it linearly.
    changes = [k for k in range(1, len(rows)) if rows[k]["strokes_done"] != rows[k - 1]["strokes_done"]]
    assert len(changes) == STROKES
    previous = (0, 0.0)
    for k in changes:
        n, w = rows[k]["strokes_done"], rows[k]["max_wear_depth"]
        rate = (w - previous[1]) / (n - previous[0])
        seen = rows[k + 1]
        assert abs(seen["wear_per_stroke"] - rate) <= 1e-12 * rate
        assert abs(seen["predicted_tool_life"] - (n + (WEAR_LIMIT - w) / rate)) <= 1e-9 * seen["predicted_tool_life"]
        previous = (n, w)
    # Every stroke wears the die by about the same amount: mu(alpha) softens little in 2 mm of draw.
    rates = [rows[k + 1]["wear_per_stroke"] for k in changes]
    assert max(rates) / min(rates) < 1.05, rates
