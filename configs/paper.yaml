# The paper's configuration: "Motion Planning Method for Home Service Robot Based on Bezier
# Curve" (§2: A* path -> minimum snap -> safety corridor + trapezoidal time allocation ->
# Bezier minimum-snap QP). Every key is documented in docs/configs.md; the ablations in
# configs/ablations/ include this file and change a few lines.
name: paper

map:
  # §3 builds the maps with Gmapping: cells it never observed are not known to be free.
  unknown: occupied

robot:
  # §3: "Service robot v_max = 0.25 m/s, a_max = 0.25 m/s^2". Eq. 8 bounds each axis.
  v_max: 0.25
  a_max: 0.25
  # The paper gives no footprint. 0.2 m is the radius of a typical round home service
  # robot base (~0.4 m across), fits the generated homes' 0.9 m doorways with 0.25 m to
  # spare on each side, and is the radius the home generator keeps connected
  # (core/home_generator.h: robot_radius_m = 0.2).
  radius: 0.2

search:
  # §2.1, §2.2: A* on the occupancy grid (8-connected, no corner cutting).
  type: astar
  connectivity: 8

simplify:
  # §2.2: "a path consisting of a series of discrete waypoints that are sparse".
  type: line_of_sight

corridor:
  # §2.3, Fig. 2: boxes grown around the path until they touch obstacles.
  type: box_inflation
  max_half_size: 2.0

timealloc:
  # §2.3, Fig. 3b: the trapezoidal velocity profile instead of uniform time (Fig. 3a).
  type: trapezoidal

formulation:
  # §2.3, eqs. 5-12: Bezier segments inside the corridor boxes, minimum snap.
  type: bezier_corridor
  degree: 7          # eq. 1: 7th-order polynomials (eq. 5's Bernstein form of the same)
  minimize: snap     # eqs. 2 and 12
  continuity: 3      # eq. 10: position, velocity, acceleration and jerk at every joint
  boundary_order: 3  # eq. 9: position, velocity, acceleration and jerk fixed at both ends
  # Continuity and boundary are exact for every backend: the optimizer projects the QP's x
  # onto those equality rows after the solve (docs/bezier_corridor.md, project_equalities).

# Not in the paper: when the trapezoidal times are too short for the limits around the
# corners (an infeasible QP), the paper says nothing. trajlab takes the smallest departure from
# its allocation: the smallest common factor of all durations, to 1 %, that makes the QP
# feasible (docs/time_optimization.md). A feasible allocation is solved once, unchanged. The
# blind x1.5 retries of earlier releases are the ablation configs/ablations/timeopt_scale_retry.yaml.
timeopt:
  type: min_scale
  tolerance: 0.01
  min_factor: 1.0   # never faster than the paper's allocation: a feasible one is kept as it is

qp:
  # §2.3 says only "the QP solver is used"; ipm is trajlab's interior-point backend
  # (docs/qp_ipm.md): 11-18 iterations on the corridor QPs where admm needs thousands
  # (configs/ablations/qp_admm.yaml). eps 1e-8: min_scale pushes the durations onto the
  # limits, where an answer within 1e-6 can exceed a hodograph bound by more than
  # verification allows.
  type: ipm
  eps_abs: 1.0e-8
  eps_rel: 1.0e-8
