# `trajlab reproduce paper`: what it runs (docs/reproduction.md). Paths are relative to this
# file.
environments: [simple_home.yaml, complex_home.yaml]
planner: planner.yaml              # Figs. 2, 4, 5 and claims 1-5
uniform: uniform_timealloc.yaml    # Fig. 3 and claim 6
min_snap: min_snap_waypoints.yaml  # the overshoot figure and claim 5
output:
  trajectory_spacing: 0.05   # s between rows of the trajectory CSVs behind the figures
  profile_samples: 201       # samples of each continuous velocity profile (Fig. 3)
claims:
  # Claim 5: the §2.2 trajectory "leaves the corridor" when a sample is farther than this
  # outside the union of the corridor's boxes (one cell: less is grid noise), m.
  corridor_exit_tolerance: 0.05
  # Claim 6b (duration) depends on how an infeasible allocation is handled: besides the
  # planner's own time optimiser (min_scale), it is evaluated with the x1.5 retries and with
  # per-segment minimum time (timeopt.type, each with its defaults; docs/time_optimization.md).
  duration_timeopts: [scale_retry, min_time]
