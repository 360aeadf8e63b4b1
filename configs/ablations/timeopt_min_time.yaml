# Per-segment minimum-time durations (ρ = 0), every iterate a verified corridor QP
# (docs/time_optimization.md), instead of the paper's allocation scaled by min_scale.
include: ../paper.yaml
name: timeopt_min_time
timeopt:
  type: min_time
  time_weight: 0.0
  min_factor: 0.01   # start from the global minimum factor, below 1 when the allocation allows it
