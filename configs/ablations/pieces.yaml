# The paper's planner (min_scale) with several Bezier pieces per corridor box: box j's segment
# is split into ceil(length / 0.5 m) pieces that all stay in box j. The paper gives each box one
# degree-7 segment; eq. 8 bounds its hodograph control points, which on a long rest-to-rest
# segment are up to 3.2x the curve's peak speed, so one segment per box is far slower than
# the limits (docs/time_optimization.md, "Pieces").
include: ../paper.yaml
name: pieces
formulation:
  max_piece_length: 0.5
