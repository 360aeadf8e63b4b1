# §2.2: the minimum-snap trajectory through the A* waypoints (eqs. 1-4), no corridor and no
# limits: the trajectory the paper says overshoots (claim 5). Equality constraints only, so
# the exact `kkt` backend solves it (see ../ablations/min_snap_waypoints.yaml).
include: planner.yaml
name: paper_min_snap
corridor: {type: none}
formulation: {type: min_snap, degree: 7, minimize: snap}
qp: {type: kkt}
