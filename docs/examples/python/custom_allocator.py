"""A time allocator written in Python, registered by name and used by a config.

    PYTHONPATH=build/release/python /usr/bin/python3 docs/examples/python/custom_allocator.py
"""
import pathlib

import numpy as np
import trajlab

root = pathlib.Path(__file__).resolve().parents[3]


class CruiseAllocator:
    """Every segment at cruise × v_max, plus the time to reach that speed at a_max."""

    options = {"cruise": 0.6}  # read from the timealloc section, checked like a C++ type's keys

    def __init__(self, cruise):
        self.cruise = cruise

    def allocate(self, waypoints, segment_lengths, limits):
        speed = self.cruise * limits["v_max"]
        return [length / speed + speed / limits["a_max"] for length in segment_lengths]


trajlab.register_time_allocator("cruise", CruiseAllocator, "cruise at a fraction of v_max")
config = {"name": "cruise", "robot": {"radius": 0.2, "v_max": 0.25, "a_max": 0.25},
          "search": {"type": "astar"}, "simplify": {"type": "line_of_sight"},
          "corridor": {"type": "box_inflation"}, "timealloc": {"type": "cruise", "cruise": 0.7},
          "formulation": {"type": "bezier_corridor",
                          "time_scaling_retry": {"factor": 1.5, "max_tries": 6}},
          "qp": {"type": "ipm"}}
pipeline = trajlab.Pipeline(config)
prepared = pipeline.prepare(trajlab.load_map(str(root / "tests/data/rosmaps/turtlebot3_world/map.yaml")))
result = pipeline.plan(prepared, (-1.6, -0.6), (1.6, 0.6))
print(result.status, "durations", np.round(result.durations, 3))
t = np.linspace(0.0, result.trajectory.total_duration, 5)
print("speed at", np.round(t, 2), "=", np.round(np.linalg.norm(result.trajectory.velocity(t), axis=1), 3))
