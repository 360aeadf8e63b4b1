# The paper's planner with Euclidean instead of per-axis limits: ‖v‖ <= v_max and
# ‖a‖ <= a_max on the whole curve (every hodograph control point inside the 16-gon inscribed
# in the limit disc; docs/bezier_corridor.md, "Euclidean limits"). Eq. 8 bounds each axis, so
# the paper's plans may reach sqrt(2) x v_max in norm on diagonals; these may not, and take
# longer (time_scaling_retry lengthens what the trapezoidal times cannot keep).
include: ../paper.yaml
name: limits_euclidean
robot:
  limits: euclidean
  limit_polygon_sides: 16
