# scale_retry on the uniform allocation: claim (6b) under the x1.5 retries.
include: timeopt_scale_retry.yaml
name: timeopt_scale_retry_uniform
timealloc: {type: uniform}
