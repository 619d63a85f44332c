"""The FMU's documentation/index.html (the generated FMU reference) against what fmpy reads from
the same FMU: every variable of modelDescription.xml, read with fmpy.read_model_description, has
a row in the page with the same causality, variability, unit, start and description; and every
variable that the `fmpy info` command line lists shows the same causality, start, unit and
description as the page. Also: the FMU ships the license files of the repository."""

import glob
import os
import subprocess
import sys
import zipfile
from html.parser import HTMLParser

import pytest
from fmpy import read_model_description

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
FMUS = sorted(glob.glob(os.path.join(ROOT, "dist", "*.fmu")))
# Columns of the variable tables of the page.
COLUMNS = ["name", "valueReference", "causality", "variability", "initial", "type", "unit",
           "displayUnit", "start", "min", "max", "description"]


class VariableRows(HTMLParser):
    """Cell texts of every <tr id="var-..."> row."""

    def __init__(self):
        super().__init__()
        self.rows = {}
        self._row = None
        self._cell = None

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        if tag == "tr" and attrs.get("id", "").startswith("var-"):
            self._row = (attrs["id"][4:], [])
        elif tag == "td" and self._row is not None:
            self._cell = []

    def handle_data(self, data):
        if self._cell is not None:
            self._cell.append(data)

    def handle_endtag(self, tag):
        if tag == "td" and self._row is not None and self._cell is not None:
            self._row[1].append("".join(self._cell))
            self._cell = None
        elif tag == "tr" and self._row is not None:
            name, cells = self._row
            self.rows[name] = dict(zip(COLUMNS, cells))
            self._row = None


def documentation_rows(fmu):
    with zipfile.ZipFile(fmu) as z:
        html = z.read("documentation/index.html").decode("utf-8")
    parser = VariableRows()
    parser.feed(html)
    return html, parser.rows


def fmpy_info_variables(fmu):
    """(name, causality, start, unit, description) of each variable `fmpy info` lists. fmpy 0.3
    writes each row as '  {:18} {:10} {:>23}  {:8} {}' and shortens names longer than 18
    characters to '...' and their last 15."""
    fmpy_cli = os.path.join(os.path.dirname(sys.executable), "fmpy")
    done = subprocess.run([fmpy_cli, "info", fmu], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    lines = done.stdout.splitlines()
    k = next(i for i, l in enumerate(lines) if l.strip().startswith("Name") and "Causality" in l)
    out = []
    for line in lines[k + 1:]:
        if not line.strip():
            break
        out.append((line[2:20].strip(), line[21:31].strip(), line[32:55].strip(), line[57:65].strip(), line[66:]))
    return out


def shortened(name):
    return name if len(name) <= 18 else "..." + name[-15:]


def test_fmus_were_built():
    assert len(FMUS) >= 2, "run ./build_fmu.sh first"


@pytest.mark.parametrize("fmu", FMUS, ids=os.path.basename)
def test_fmpy_info_and_documentation_agree_with_model_description(fmu):
    md = read_model_description(fmu)
    html, rows = documentation_rows(fmu)
    assert md.coSimulation.modelIdentifier in html and md.guid in html
    assert len(rows) == len(md.modelVariables), "one row per variable"
    for v in md.modelVariables:
        row = rows.get(v.name)
        assert row is not None, f"{v.name} is not in documentation/index.html"
        expected = {"name": v.name, "valueReference": str(v.valueReference), "causality": v.causality,
                    "variability": v.variability, "type": v.type, "unit": v.unit or "",
                    "start": "" if v.start is None else str(v.start), "description": v.description or ""}
        assert {k: row[k] for k in expected} == expected, v.name
    listed = fmpy_info_variables(fmu)
    interface = [v for v in md.modelVariables if v.causality in ("input", "output")]
    assert len(listed) == len(interface)
    for (name, causality, start, unit, description), v in zip(listed, interface):
        row = rows[v.name]
        assert name == shortened(v.name)
        assert (causality, start, unit, description) == (row["causality"], row["start"], row["unit"], row["description"]), v.name


@pytest.mark.parametrize("fmu", FMUS, ids=os.path.basename)
def test_fmu_ships_the_license_files(fmu):
    with zipfile.ZipFile(fmu) as z:
        for name in ("LICENSE-MIT", "LICENSE-APACHE"):
            with open(os.path.join(ROOT, name), "rb") as f:
                assert z.read(f"documentation/{name}") == f.read(), name
