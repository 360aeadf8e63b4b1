"""trajlab from Python: the configured planner, its stages alone, stages written in Python,
benchmark sweeps and their rows as a pandas DataFrame (docs/python.md)."""

from trajlab._trajlab import (  # noqa: F401  (the public API)
    ConfigError,
    GridMap,
    Pipeline,
    PlanResult,
    PreparedMap,
    Trajectory,
    allocate_time,
    bench,
    build_info,
    load_map,
    path_search_types,
    qp_backend_types,
    register_path_search,
    register_time_allocator,
    search,
    solve_qp,
    time_allocator_types,
    unregister_path_search,
    unregister_time_allocator,
)
from trajlab.runs import read_runs  # noqa: F401
