# Stand-in for the paper's complex environment (§3, Fig. 5: "49 obstacles"): the simple home
# with the same seed and 25 more furniture pieces (the generator extends a home when only the
# count grows, so every obstacle of the simple home is here too).
include: simple_home.yaml
name: complex
title: "Complex environment (49 obstacles)"
home:
  obstacles: 49
paper:
  figure: 5
  steep_turns: 12
  smooth_turns: 3
