"""trajlab.read_runs: DIR/runs.jsonl as a typed DataFrame."""

import pandas as pd
import pytest

import trajlab


def test_rows_are_flattened_and_typed(tmp_path):
    (tmp_path / "runs.jsonl").write_text(
        '{"run_id": "a/m/q0/r0", "variant": "a", "status": "success",'
        ' "metrics": {"cost": 1.5, "segments": 3, "overshoot_m": null}, "verification":'
        ' {"passed": true}}\n'
        '{"run_id": "b/m/q0/r0", "variant": "b", "status": "infeasible",'
        ' "metrics": {"cost": null, "segments": 0, "overshoot_m": null}, "verification":'
        ' {"passed": false}}\n'
        '{"run_id": "c/m/q0/r0", "var')  # the partial tail an interrupted sweep leaves
    rows = trajlab.read_runs(tmp_path)
    assert rows["run_id"].tolist() == ["a/m/q0/r0", "b/m/q0/r0"]
    assert rows["metrics.cost"].dtype == "float64" and pd.isna(rows["metrics.cost"][1])
    assert rows["metrics.overshoot_m"].dtype == "float64"  # all null: NaN, not object
    assert rows["metrics.segments"].dtype == "int64"
    assert rows["verification.passed"].dtype == "bool"
    assert rows["variant"].dtype == "category"


def test_a_malformed_complete_line_names_its_number(tmp_path):
    (tmp_path / "runs.jsonl").write_text('{"run_id": "a"}\nnot json\n')
    with pytest.raises(ValueError, match="runs.jsonl:2"):
        trajlab.read_runs(tmp_path)
