# The paper's configuration with the `ceres` QP backend instead of ipm.
include: ../paper.yaml
name: qp_ceres
qp: {type: ceres}
