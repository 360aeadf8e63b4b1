# The paper's configuration with `ipm`, whose retries lengthen only the segments the
# infeasibility certificate implicates (formulation.time_scaling_retry.scope,
# docs/bezier_corridor.md) instead of every duration. Each retry lengthens fewer segments, so
# it is allowed twice the paper's tries: with 6, 4 of the complex home's (seed 3) 11 queries
# were still infeasible; with 12 all plan.
include: ../paper.yaml
name: qp_ipm_implicated_retry
qp: {type: ipm}
formulation:
  time_scaling_retry:
    scope: implicated
    max_tries: 12
