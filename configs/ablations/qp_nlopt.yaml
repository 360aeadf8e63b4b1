# The paper's configuration with the `nlopt` QP backend (SLSQP) instead of ipm, at the
# tolerances of the earlier paper configuration (1e-6) and with a plan time limit of 120 s
# (min_scale makes about 8 solves per plan, each dense SLSQP solve takes up to seconds).
include: ../paper.yaml
name: qp_nlopt
plan: {time_limit: 120}
qp: {type: nlopt, eps_abs: 1.0e-6, eps_rel: 1.0e-6}
