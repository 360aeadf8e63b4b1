# Fig. 3a: the same planner with uniform (constant-speed) time allocation instead of the
# trapezoidal profile (Fig. 3b), on the same corridor (claim 6).
include: planner.yaml
name: paper_uniform
timealloc: {type: uniform}
