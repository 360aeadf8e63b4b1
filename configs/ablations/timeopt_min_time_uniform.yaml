# min_time started from the uniform allocation: claim (6b) under per-segment time optimisation.
include: timeopt_min_time.yaml
name: timeopt_min_time_uniform
timealloc: {type: uniform}
