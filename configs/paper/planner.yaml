# The planner of the reproduction: exactly the paper's configuration (../paper.yaml: A*,
# line-of-sight waypoints, box corridor, trapezoidal time, Bezier minimum snap, v_max =
# a_max = 0.25). The two variants below include this file and change only what they name.
include: ../paper.yaml
name: paper_reproduction  # = ../paper.yaml; names of shipped configs are unique
