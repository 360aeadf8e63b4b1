# The recommended planner: the paper's front end and corridor QP (configs/paper.yaml) with the
# interior-point backend and per-segment minimum-time durations that keep every hard
# constraint (docs/time_optimization.md), under Euclidean limits: ‖v‖ <= v_max and
# ‖a‖ <= a_max on the whole curve instead of eq. 8's per-axis bounds (GCOPTER's setting;
# docs/bezier_corridor.md, "Euclidean limits").
include: paper.yaml
name: fast
robot:
  # Every hodograph control point in the 16-gon inscribed in the limit disc: the norm holds
  # on the whole curve, giving up at most cos(pi/16) = 0.981 of the limit between vertices.
  limits: euclidean
  limit_polygon_sides: 16
formulation:
  time_scaling_retry: {max_tries: 0}
qp:
  type: ipm
  eps_abs: 1.0e-8
  eps_rel: 1.0e-8
timeopt:
  type: min_time
