"""Stages written in Python, registered by name and run through configs and bench sweeps."""

import json
import threading

import numpy as np
import pytest

import trajlab

V_MAX = 0.25


class ConstantSpeed:
    """Every segment at speed_fraction × v_max; records what it was given."""

    options = {"speed_fraction": 1.0, "divisor": 1}
    calls = []

    def __init__(self, speed_fraction, divisor):
        assert isinstance(divisor, int)  # an int default is read as an integer key
        self.speed_fraction = speed_fraction / divisor

    def allocate(self, waypoints, segment_lengths, limits):
        ConstantSpeed.calls.append((np.array(waypoints), list(segment_lengths), dict(limits)))
        return [length / (self.speed_fraction * limits["v_max"]) for length in segment_lengths]


class Failing:
    def allocate(self, waypoints, segment_lengths, limits):
        raise RuntimeError("no durations today")


class StraightLine:
    """The segment from start to goal (the pipeline densifies it), or no path."""

    def search(self, occupancy, start, goal):
        assert not occupancy.flags.writeable
        return [start, goal] if occupancy.max() == 0 else None


@pytest.fixture(autouse=True)
def registered():
    ConstantSpeed.calls.clear()
    trajlab.register_time_allocator("py_constant_speed", ConstantSpeed, "constant speed")
    trajlab.register_time_allocator("py_failing", Failing)
    trajlab.register_path_search("py_straight_line", StraightLine)
    yield
    trajlab.unregister_time_allocator("py_constant_speed")
    trajlab.unregister_time_allocator("py_failing")
    trajlab.unregister_path_search("py_straight_line")


def config(search="astar", timealloc=None):
    return {"name": "python_stages",
            "robot": {"radius": 0.2, "v_max": V_MAX, "a_max": 0.25},
            "search": {"type": search}, "simplify": {"type": "line_of_sight"},
            "corridor": {"type": "none"},
            "timealloc": timealloc or {"type": "py_constant_speed", "speed_fraction": 1.0,
                                       "divisor": 2, "factor": 0.8},
            "formulation": {"type": "min_snap"}, "qp": {"type": "kkt"}}


def l_shaped_room():
    """An empty 6 m × 4 m room at 0.1 m with a wall from the bottom up to y = 2.5 m at x = 3 m."""
    cells = np.zeros((40, 60), dtype=np.uint8)
    cells[:25, 29:31] = 1
    return trajlab.GridMap(cells, 0.1)


def plan(cfg, grid, start=(1.0, 1.0), goal=(5.0, 1.0)):
    pipeline = trajlab.Pipeline(cfg)
    return pipeline.plan(pipeline.prepare(grid), start, goal)


def test_python_allocator_is_called_and_its_durations_used():
    result = plan(config(), l_shaped_room())
    assert result.status == "success", result.message
    assert result.stages["timealloc"]["type"] == "py_constant_speed"
    assert len(ConstantSpeed.calls) == 1
    waypoints, lengths, limits = ConstantSpeed.calls[0]
    # min_snap allocates on start, the inner simplified waypoints, goal: the path's turns.
    assert waypoints.tolist() == result.segment_points.tolist()
    assert waypoints[0].tolist() == [1.0, 1.0] and waypoints[-1].tolist() == [5.0, 1.0]
    by_hand = np.linalg.norm(np.diff(waypoints, axis=0), axis=1)
    assert lengths == pytest.approx(by_hand, rel=1e-15)
    assert limits["v_max"] == pytest.approx(0.8 * V_MAX)  # timealloc.factor applied
    assert len(lengths) >= 2  # the wall forces a turn
    assert result.durations.tolist() == pytest.approx(by_hand / (0.5 * 0.8 * V_MAX), rel=1e-12)


def test_python_allocator_keys_are_checked_like_builtin_ones():
    with pytest.raises(trajlab.ConfigError, match="speed_fractoin"):
        trajlab.Pipeline(config(timealloc={"type": "py_constant_speed", "speed_fractoin": 1}))
    with pytest.raises(trajlab.ConfigError, match="divisor"):
        trajlab.Pipeline(config(timealloc={"type": "py_constant_speed", "divisor": 1.5}))
    assert "py_constant_speed" in trajlab.time_allocator_types()
    with pytest.raises(ValueError, match="already registered"):
        trajlab.register_time_allocator("py_constant_speed", ConstantSpeed)


def test_python_exception_is_the_stage_failure_message():
    result = plan(config(timealloc={"type": "py_failing"}), l_shaped_room())
    assert result.failed_stage == "timealloc"
    assert "no durations today" in result.message


def test_python_search_runs_through_the_pipeline():
    empty = trajlab.GridMap(np.zeros((40, 60), dtype=np.uint8), 0.1)
    # Outside the map is free here, so the inflated map of an empty room has no occupied cell
    # (by default the map's edge is an obstacle for the footprint: docs/reliability.md).
    open_room = config(search="py_straight_line", timealloc={"type": "uniform"})
    open_room["map"] = {"outside": "free"}
    result = plan(open_room, empty, goal=(5.0, 3.0))
    assert result.status == "success", result.message
    assert result.stages["search"]["type"] == "py_straight_line"
    assert result.waypoints == pytest.approx(np.array([[1.05, 1.05], [5.05, 3.05]]))
    blocked = plan(config(search="py_straight_line"), l_shaped_room())
    assert blocked.failed_stage == "search" and "no path" in blocked.message


def test_bench_with_jobs_2_and_a_python_stage_does_not_deadlock(source_dir, turtlebot_map,
                                                                tmp_path):
    variant = tmp_path / "py.yaml"
    variant.write_text(f"include: {source_dir / 'configs/paper.yaml'}\nname: py\n"
                       "timealloc: {type: py_constant_speed, speed_fraction: 0.5}\n")
    suite = {"name": "python_stage", "repeats": 2,
             "maps": [{"file": str(turtlebot_map)}],
             "queries": {"pairs": [{"start": [-1.6, -0.6], "goal": [1.6, 0.6]},
                                   {"start": [1.6, 0.6], "goal": [-1.6, -0.6]}]},
             "variants": [{"config": str(variant)}]}
    outcome = {}
    worker = threading.Thread(
        target=lambda: outcome.update(trajlab.bench(suite, out=str(tmp_path / "out"), jobs=2)))
    worker.start()
    worker.join(timeout=240)
    assert not worker.is_alive(), "bench with jobs=2 and a Python allocator did not finish"
    assert outcome["ran"] == 4 and outcome["write_errors"] == 0
    assert len(ConstantSpeed.calls) >= 4
    rows = trajlab.read_runs(tmp_path / "out")
    assert len(rows) == 4
    assert set(rows["stages.timealloc.type"]) == {"py_constant_speed"}
    raw = [json.loads(line) for line in (tmp_path / "out/runs.jsonl").read_text().splitlines()]
    assert rows.sort_values("run_id")["metrics.duration_s"].tolist() == [
        r["metrics"]["duration_s"] for r in sorted(raw, key=lambda r: r["run_id"])]
