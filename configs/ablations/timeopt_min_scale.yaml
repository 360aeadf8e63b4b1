# The paper's planner with ipm and the smallest global factor of the trapezoidal durations
# that makes the corridor QP feasible (docs/time_optimization.md), instead of ×1.5 retries.
include: qp_ipm.yaml
name: timeopt_min_scale
formulation:
  time_scaling_retry: {max_tries: 0}   # the time optimiser chooses the durations
# Tight tolerances: these optimisers push the durations onto the limits, where a QP answer
# within eps 1e-6 can still exceed a hodograph bound by more than verification allows.
qp: {eps_abs: 1.0e-8, eps_rel: 1.0e-8}
timeopt:
  type: min_scale
  tolerance: 0.01
