# The paper's configuration with the `ceres` QP backend instead of ipm. At the tolerances of
# the earlier paper configuration (1e-6; ceres' augmented Lagrangian does not reach 1e-8 on
# these QPs in its outer-iteration budget) and with a plan time limit of 120 s: min_scale makes
# about 8 solves per plan and a ceres solve of a complex-home QP takes seconds, so the default
# 10 s would measure the limit instead of the backend.
include: ../paper.yaml
name: qp_ceres
plan: {time_limit: 120}
qp: {type: ceres, eps_abs: 1.0e-6, eps_rel: 1.0e-6}
