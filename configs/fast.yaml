# The recommended planner: the paper's front end and corridor QP (configs/paper.yaml) with the
# interior-point backend and per-segment minimum-time durations that keep every hard
# constraint (docs/time_optimization.md). Limits are per axis as in eq. 8.
include: paper.yaml
name: fast
formulation:
  time_scaling_retry: {max_tries: 0}
qp:
  type: ipm
  eps_abs: 1.0e-8
  eps_rel: 1.0e-8
timeopt:
  type: min_time
