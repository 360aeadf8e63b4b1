# The paper's configuration with the formulation's own retries, which lengthen only the
# segments the infeasibility certificate implicates (formulation.time_scaling_retry.scope,
# docs/bezier_corridor.md) instead of every duration, in place of min_scale. Each retry
# lengthens fewer segments, so it is allowed twice the x1.5 retries' tries: with 6, 4 of the
# complex home's (seed 3) 11 queries were still infeasible; with 12 all plan.
include: ../paper.yaml
name: qp_ipm_implicated_retry
timeopt: {type: single}
formulation:
  time_scaling_retry:
    factor: 1.5
    scope: implicated
    max_tries: 12
