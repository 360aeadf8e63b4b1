"""Per-call cost of a Python time allocator against the built-in `uniform` (docs/python.md).

    PYTHONPATH=build/release/python /usr/bin/python3 docs/examples/python/allocator_overhead.py
"""
import time

import numpy as np
import trajlab


class Uniform:
    def allocate(self, waypoints, segment_lengths, limits):
        return [length / limits["v_max"] for length in segment_lengths]


trajlab.register_time_allocator("py_uniform", Uniform)
points = np.cumsum(np.ones((11, 2)), axis=0)  # 10 segments
calls = 20000
for name in ("uniform", "py_uniform"):
    trajlab.allocate_time(points, v_max=0.25, a_max=0.25, type=name)  # warm up
    began = time.perf_counter()
    for _ in range(calls):
        trajlab.allocate_time(points, v_max=0.25, a_max=0.25, type=name)
    print(f"{name:>10}: {(time.perf_counter() - began) / calls * 1e6:.1f} µs per allocate_time call")
