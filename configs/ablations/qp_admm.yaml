# The paper's planner as trajlab ran it before ipm became the default: the OSQP-style `admm`
# backend at its default tolerances (1e-6) with blind x1.5 time-scaling retries. admm needs
# 3 000-11 000 iterations on the complex home's corridor QPs at 1e-6 (docs/bezier_corridor.md,
# "Conditioning"); this ablation keeps the single solve with retries that trajlab ran with
# admm, so the backend comparison is the one earlier results were reported with.
include: ../paper.yaml
name: qp_admm
timeopt: {type: single}
formulation:
  time_scaling_retry: {factor: 1.5, max_tries: 6}
qp:
  type: admm
  eps_abs: 1.0e-6
  eps_rel: 1.0e-6
  # Since success also needs the duality gap (docs/qp.md), 4 of the 17 paper_ablation
  # queries (complex home) reach even 50 000 iterations (docs/benchmarks.md).
  max_iter: 50000
