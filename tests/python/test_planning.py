"""Pipeline.plan from Python against `trajlab plan` on the same query."""

import json

import numpy as np
import pytest

import trajlab

START, GOAL = (-1.6, -0.6), (1.6, 0.6)  # open floor of turtlebot3_world (as plan_command_test)


@pytest.fixture(scope="module")
def paper_plan(source_dir, turtlebot_map):
    pipeline = trajlab.Pipeline(source_dir / "configs/paper.yaml")
    prepared = pipeline.prepare(trajlab.load_map(str(turtlebot_map)))
    return pipeline.plan(prepared, START, GOAL)


@pytest.fixture(scope="module")
def cli_plan(source_dir, turtlebot_map, cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("plan")
    cli("plan", "--config", source_dir / "configs/paper.yaml", "--map", turtlebot_map,
        "--start", "%r,%r" % START, "--goal", "%r,%r" % GOAL, "--out", out)
    return {name: json.loads((out / (name + ".json")).read_text())
            for name in ("metrics", "trajectory", "corridor")}


def test_plan_metrics_equal_the_cli_to_the_last_digit(paper_plan, cli_plan):
    assert paper_plan.status == "success" and cli_plan["metrics"]["status"] == "success"
    assert paper_plan.metrics == cli_plan["metrics"]["metrics"]
    ours, theirs = paper_plan.to_json(), cli_plan["metrics"]
    for key in ("objective", "iterations", "tries", "primal_residual"):
        assert ours["qp"][key] == theirs["qp"][key], key


def test_trajectory_evaluates_the_cli_coefficients(paper_plan, cli_plan):
    segments = cli_plan["trajectory"]["segments"]
    trajectory = paper_plan.trajectory
    assert list(trajectory.durations) == [s["duration_s"] for s in segments]
    assert list(paper_plan.durations) == [s["duration_s"] for s in segments]
    # At a segment's start τ = 0 the position is a_0; at its end τ = 1 it is Σ a_i.
    starts = np.array([s["start_time_s"] for s in segments])
    at_start = trajectory.position(starts)
    at_end = trajectory.position(starts + trajectory.durations)
    for j, segment in enumerate(segments):
        for d, axis in enumerate("xy"):
            a = segment["coefficients"][axis]
            assert at_start[j, d] == pytest.approx(a[0], abs=1e-9)  # joints agree to 2e-10
            assert at_end[j, d] == pytest.approx(sum(a), abs=1e-9)
    assert trajectory.velocity(0.0) == pytest.approx([0.0, 0.0], abs=1e-9)  # rest to rest
    assert trajectory.position(np.linspace(0, trajectory.total_duration, 7)).shape == (7, 2)


def test_control_points_and_corridor_are_the_cli_ones(paper_plan, cli_plan):
    segments = cli_plan["trajectory"]["segments"]
    points = paper_plan.control_points
    assert points.shape == (len(segments), 2, 8)  # degree 7
    assert points[0, 0].tolist() == segments[0]["control_points"]["x"]
    boxes = [[*b["min"], *b["max"]] for b in cli_plan["corridor"]["boxes"]]
    assert paper_plan.corridor_boxes.tolist() == boxes
    assert paper_plan.path.shape[1] == 2 and paper_plan.waypoints.shape[1] == 2


def test_numpy_occupancy_map_plans_like_the_file(source_dir, turtlebot_map, paper_plan):
    loaded = trajlab.load_map(str(turtlebot_map))
    rebuilt = trajlab.GridMap(np.array(loaded.occupancy), loaded.resolution, loaded.origin)
    pipeline = trajlab.Pipeline(source_dir / "configs/paper.yaml")
    result = pipeline.plan(pipeline.prepare(rebuilt), START, GOAL)
    assert result.metrics == paper_plan.metrics


def test_occupancy_is_a_read_only_view():
    grid = trajlab.GridMap(np.zeros((3, 4), dtype=np.uint8), 0.5, (1.0, 2.0))
    view = grid.occupancy
    assert view.shape == (3, 4) and not view.flags.writeable
    assert grid.cell_center(0, 0).tolist() == [1.25, 2.25]


def test_bad_input_raises_with_trajlab_messages(source_dir):
    with pytest.raises(trajlab.ConfigError, match="unknown QP backend type 'nosuch'|nosuch"):
        trajlab.Pipeline({"name": "x", "search": {"type": "astar"},
                          "simplify": {"type": "line_of_sight"}, "corridor": {"type": "none"},
                          "timealloc": {"type": "trapezoidal"},
                          "formulation": {"type": "min_snap"}, "qp": {"type": "nosuch"}})
    with pytest.raises(trajlab.ConfigError, match="colour"):
        trajlab.Pipeline({"name": "x", "colour": 1})
    with pytest.raises(trajlab.ConfigError):
        trajlab.Pipeline(source_dir / "configs/does_not_exist.yaml")
    with pytest.raises(ValueError, match="does_not_exist"):
        trajlab.load_map("does_not_exist.yaml")
    with pytest.raises(ValueError, match="expected 0 \\(free\\), 1 \\(occupied\\) or 2"):
        trajlab.GridMap(np.full((2, 2), 7), 1.0)


def test_a_failed_plan_is_a_status_not_an_exception(source_dir, turtlebot_map):
    pipeline = trajlab.Pipeline(source_dir / "configs/paper.yaml")
    result = pipeline.plan(pipeline.prepare(trajlab.load_map(str(turtlebot_map))),
                           (-100.0, 0.0), GOAL)
    assert result.status == "invalid_input" and result.failed_stage == "input"
    assert result.trajectory is None
