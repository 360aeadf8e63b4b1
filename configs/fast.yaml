# The recommended planner: the paper's front end and corridor QP (configs/paper.yaml, ipm) with
# the changes that make its trajectories as fast as the limits allow while keeping every hard
# constraint (docs/time_optimization.md):
#  - Euclidean limits: ‖v‖ <= v_max and ‖a‖ <= a_max on the whole curve instead of eq. 8's
#    per-axis bounds (a home robot's limit is a norm; GCOPTER's setting);
#  - several Bezier pieces per corridor box, so that the hull bounds of eq. 8 are not 3x
#    conservative on long segments;
#  - per-segment minimum-time durations (min_time) within a budget of QP solves.
# Measured on the 17 paper_ablation queries: docs/time_optimization.md, "Measured".
include: paper.yaml
name: fast
robot:
  # Every hodograph control point in the 16-gon inscribed in the limit disc: the norm holds
  # on the whole curve, giving up at most cos(pi/16) = 0.981 of the limit between vertices.
  limits: euclidean
  limit_polygon_sides: 16
formulation:
  max_piece_length: 0.5   # m: box j's segment becomes ceil(length / 0.5) pieces in box j
timeopt:
  type: min_time
  min_factor: 0.01        # min_scale's start may be faster than the allocation
  initial_step: 0.16
  min_step: 0.04
  # 30 solves: on the 17 paper_ablation queries a median 0.94x the trapezoidal reference
  # (worst 1.14x) at ~0.73 s per plan; the best verified answer so far is returned when the
  # budget is spent.
  max_solves: 30
