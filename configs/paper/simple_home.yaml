# Stand-in for the paper's simple environment (§3, Fig. 4: "24 obstacles"). The paper's
# Gmapping maps are not published, so trajlab generates a home of the same kind
# (core/home_generator.h, docs/environments.md): 10 m × 10 m at 0.05 m (Gmapping's default
# resolution), 2 × 2 rooms with doorways, and exactly 24 furniture rectangles.
#
# Seed rule (docs/reproduction.md): the first seed, counting from 1, for which both homes
# generate, PickStartGoalAcrossHome finds a connected start and goal across the home, and
# the paper's pipeline plans on both. Seed 1 satisfies it, so it is used; no other seed was
# tried. The complex home uses the same seed, so it contains this one (docs/environments.md).
name: simple
title: "Simple environment (24 obstacles)"
home:
  width: 10.0
  height: 10.0
  resolution: 0.05
  rooms_x: 2
  rooms_y: 2
  obstacles: 24
  seed: 1
query:
  # Start and goal in opposite rooms, the whole robot disc (radius 0.2 m) clear.
  clearance: 0.2
paper:
  # What §3 reports for this environment (claim 1).
  figure: 4
  steep_turns: 7
  smooth_turns: 2
