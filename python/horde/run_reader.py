"""A run folder (written by `horde run`, README.md "The horde program") as Python data.

read_run(dir) gives the resolved config, the overrides, meta.json, summary.json, status.json
and the CSV records as pandas DataFrames: metrics.csv long (step, demon, metric, value) and
wide (Run.wide()), episodes.csv, timing.csv and, for a soccer series, games.csv and
baseline.csv.
"""

import dataclasses
import json
import os

import pandas as pd
import yaml


@dataclasses.dataclass
class Run:
    """One run folder's records; an absent file reads as None (or an empty DataFrame)."""

    path: str
    config: dict          # config.yaml, parsed
    config_text: str      # config.yaml as written (horde.load(run.config_path) compiles it again)
    overrides: list       # overrides.txt, one override per entry
    meta: dict            # meta.json: git commit, dirty flag, seed, host, compiler, config hash
    summary: dict         # summary.json (None while the run is running)
    status: dict          # status.json: {"status": running | done | failed | interrupted, ...}
    metrics: pd.DataFrame  # metrics.csv, long: step, demon, metric, value
    episodes: pd.DataFrame  # episodes.csv: episode, end_step, length, return_<demon>..., wall_time
    timing: pd.DataFrame    # timing.csv: step, wall_time
    games: pd.DataFrame = None     # soccer series: games.csv
    baseline: pd.DataFrame = None  # soccer series: baseline.csv

    @property
    def config_path(self):
        return os.path.join(self.path, "config.yaml")

    @property
    def demons(self):
        """Demon names in the order metrics.csv first lists them."""
        return list(dict.fromkeys(self.metrics["demon"])) if len(self.metrics) else []

    def wide(self, metric=None):
        """metrics.csv as one row per step: columns (demon, metric), or demons for one metric."""
        frame = self.metrics if metric is None else self.metrics[self.metrics["metric"] == metric]
        if metric is not None and frame.empty and metric not in set(self.metrics["metric"]):
            known = ", ".join(sorted(set(self.metrics["metric"])))
            raise KeyError(f"metric '{metric}' is not in {self.path}/metrics.csv (it has: {known})")
        columns = ["demon"] if metric is not None else ["demon", "metric"]
        table = frame.pivot_table(index="step", columns=columns, values="value", aggfunc="last", sort=False)
        return table.reindex(columns=self.demons, level=0) if metric is None else table[self.demons]


def _read_json(folder, name):
    path = os.path.join(folder, name)
    if not os.path.exists(path):
        return None
    with open(path, encoding="utf-8") as f:
        try:
            return json.load(f)
        except json.JSONDecodeError as e:
            raise ValueError(f"{path}:{e.lineno}:{e.colno}: {e.msg}") from None


def _read_csv(folder, name, **options):
    path = os.path.join(folder, name)
    if not os.path.exists(path):
        return None
    try:
        return pd.read_csv(path, **options)
    except pd.errors.EmptyDataError:
        return pd.DataFrame()
    except pd.errors.ParserError as e:
        raise ValueError(f"{path}: {e}") from None


def read_run(folder):
    """Reads a run folder; ValueError when it is not one (no config.yaml) or a record is malformed."""
    folder = os.fspath(folder)
    config_path = os.path.join(folder, "config.yaml")
    if not os.path.isdir(folder):
        raise ValueError(f"{folder}: not a folder")
    if not os.path.exists(config_path):
        raise ValueError(f"{folder}: a folder without config.yaml is not a run folder")
    with open(config_path, encoding="utf-8") as f:
        config_text = f.read()
    try:
        config = yaml.safe_load(config_text) or {}
    except yaml.YAMLError as e:
        mark = getattr(e, "problem_mark", None)
        where = f"{config_path}:{mark.line + 1}:{mark.column + 1}" if mark else config_path
        raise ValueError(f"{where}: {getattr(e, 'problem', e)}") from None
    overrides_path = os.path.join(folder, "overrides.txt")
    overrides = []
    if os.path.exists(overrides_path):
        with open(overrides_path, encoding="utf-8") as f:
            overrides = [line.rstrip("\n") for line in f if line.strip()]
    metrics = _read_csv(folder, "metrics.csv", dtype={"step": "int64", "demon": str, "metric": str, "value": "float64"},
                        keep_default_na=False, na_values=["nan", "-nan"])
    if metrics is None or metrics.empty:
        metrics = pd.DataFrame({"step": pd.Series(dtype="int64"), "demon": pd.Series(dtype=str),
                                "metric": pd.Series(dtype=str), "value": pd.Series(dtype="float64")})
    empty = pd.DataFrame()
    return Run(
        path=folder,
        config=config,
        config_text=config_text,
        overrides=overrides,
        meta=_read_json(folder, "meta.json"),
        summary=_read_json(folder, "summary.json"),
        status=_read_json(folder, "status.json"),
        metrics=metrics,
        episodes=_read_csv(folder, "episodes.csv") if os.path.exists(os.path.join(folder, "episodes.csv")) else empty,
        timing=_read_csv(folder, "timing.csv") if os.path.exists(os.path.join(folder, "timing.csv")) else empty,
        games=_read_csv(folder, "games.csv"),
        baseline=_read_csv(folder, "baseline.csv"),
    )
