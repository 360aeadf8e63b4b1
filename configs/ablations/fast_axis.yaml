# configs/fast.yaml with eq. 8's per-axis limits instead of Euclidean ones: the same pieces and
# min_time budget, so the difference is the limit's shape alone (per axis a diagonal may reach
# sqrt(2) x v_max in norm).
include: ../fast.yaml
name: fast_axis
robot:
  limits: axis
