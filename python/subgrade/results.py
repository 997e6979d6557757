"""Reading the folders plate-load writes: every CSV generically, by its header."""

import json
import os

import numpy as np


def read_csv(path):
    """A CSV with a header line as a dict of numpy float arrays keyed by the header's names (the
    columns in file order; integer-valued columns such as indices come back as floats)."""
    with open(path, encoding="utf-8") as f:
        header = f.readline().strip().split(",")
        data = np.loadtxt(f, delimiter=",", ndmin=2)
    if data.size == 0:
        data = np.zeros((0, len(header)))
    if data.shape[1] != len(header):
        raise ValueError(f"{path}: {data.shape[1]} columns but {len(header)} names in the header")
    return {name: data[:, k].copy() for k, name in enumerate(header)}


def _read_json(path):
    if not os.path.exists(path):
        return None
    with open(path, encoding="utf-8") as f:
        return json.load(f)


class ScenarioResults:
    """One scenario's folder (DIR/fixed or DIR/viscoelastic).

    timeseries, tiles, particles: dicts of numpy arrays keyed by the CSV header names (units as
    the names and docs/outputs.md say); summary: summary.json as a dict; ev: ev.json (DIN 18134)
    or None; tables: every CSV of the folder by file name without .csv."""

    def __init__(self, folder):
        self.folder = folder
        self.name = os.path.basename(os.path.normpath(folder))
        self.tables = {}
        for f in sorted(os.listdir(folder)):
            if f.endswith(".csv") and not f.startswith("checkpoint"):
                self.tables[f[:-4]] = read_csv(os.path.join(folder, f))
        self.summary = _read_json(os.path.join(folder, "summary.json"))
        self.ev = _read_json(os.path.join(folder, "ev.json"))

    @property
    def timeseries(self):
        return self.tables.get("timeseries")

    @property
    def tiles(self):
        return self.tables.get("tiles")

    @property
    def particles(self):
        return self.tables.get("particles")

    def __repr__(self):
        return f"ScenarioResults({self.folder!r}, tables={sorted(self.tables)})"


class Results(dict):
    """A plate-load output folder: a dict of ScenarioResults by scenario name ("fixed",
    "viscoelastic"), with .out (the folder), .config (config.toml's text or None) and, after
    PlateLoad.run, .info (what the run reported: particles, dt [s], wall times [s], ...)."""

    def __init__(self, out):
        super().__init__()
        self.out = str(out)
        self.info = None
        cfg = os.path.join(self.out, "config.toml")
        self.config = None
        if os.path.exists(cfg):
            with open(cfg, encoding="utf-8") as f:
                self.config = f.read()
        for name in ("fixed", "viscoelastic"):
            d = os.path.join(self.out, name)
            if os.path.isdir(d) and os.path.exists(os.path.join(d, "summary.json")):
                self[name] = ScenarioResults(d)


def read_results(out):
    """The results plate-load (the CLI or PlateLoad.run) wrote into folder ``out``. Raises
    subgrade.IoError (an OSError) when the folder does not exist."""
    from ._subgrade import IoError

    if not os.path.isdir(out):
        raise IoError(f"cannot read results: {out} is not a folder")
    return Results(out)
