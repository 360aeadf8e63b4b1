"""DIR/runs.jsonl (docs/benchmarks.md) as a pandas DataFrame."""

import json
import os

import pandas as pd

# Identity columns that hold names, kept as categories for grouping.
_CATEGORY_COLUMNS = ("suite", "variant", "config.name", "map.name", "map.source", "query.kind",
                     "status", "failed_stage")


def read_runs(directory):
    """One row per run of DIR/runs.jsonl, nested keys flattened with '.' ("metrics.cost").

    Numbers are float64 / int64 columns (a metric that was not measured is NaN), booleans
    bool, names category. A truncated last line (an interrupted sweep) is skipped, as
    `trajlab report` does; a malformed complete line raises ValueError with its line number.
    """
    path = os.path.join(os.fspath(directory), "runs.jsonl")
    with open(path, encoding="utf-8") as runs_file:
        text = runs_file.read()
    lines = text.split("\n")
    if not text.endswith("\n"):
        lines = lines[:-1]  # the partial tail of an interrupted writer
    rows = []
    for number, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        try:
            rows.append(json.loads(line))
        except json.JSONDecodeError as error:
            raise ValueError(f"{path}:{number}: not a JSON row: {error}") from None
    frame = pd.json_normalize(rows, sep=".")
    for column in frame.columns:
        values = frame[column]
        if values.dtype == object and values.map(lambda v: v is None or isinstance(v, float)).all():
            frame[column] = values.astype("float64")  # null metrics are NaN
    for column in _CATEGORY_COLUMNS:
        if column in frame.columns and frame[column].dtype == object:
            frame[column] = frame[column].astype("category")
    return frame
