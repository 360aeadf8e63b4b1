# The paper's planner with ipm and per-segment minimum-time durations (ρ = 0), every iterate a
# feasible corridor QP (docs/time_optimization.md).
include: qp_ipm.yaml
name: timeopt_min_time
formulation:
  time_scaling_retry: {max_tries: 0}   # the time optimiser chooses the durations
# Tight tolerances: these optimisers push the durations onto the limits, where a QP answer
# within eps 1e-6 can still exceed a hodograph bound by more than verification allows.
qp: {eps_abs: 1.0e-8, eps_rel: 1.0e-8}
timeopt:
  type: min_time
  time_weight: 0.0
