# The paper-faithful handling of an infeasible allocation: multiply every duration by 1.5 and
# solve again, up to 6 times (the ablation of configs/paper.yaml's min_scale,
# docs/time_optimization.md).
include: ../paper.yaml
name: timeopt_scale_retry
timeopt:
  type: scale_retry
  factor: 1.5
  max_tries: 6
