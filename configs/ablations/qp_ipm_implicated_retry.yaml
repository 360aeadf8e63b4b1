# The paper's configuration with `ipm`, whose retries lengthen only the segments the
# infeasibility certificate implicates (formulation.time_scaling_retry.scope,
# docs/bezier_corridor.md) instead of every duration.
include: ../paper.yaml
name: qp_ipm_implicated_retry
qp: {type: ipm}
formulation:
  time_scaling_retry:
    scope: implicated
