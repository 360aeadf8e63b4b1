# The paper's configuration with the `nlopt` QP backend instead of ipm.
include: ../paper.yaml
name: qp_nlopt
qp: {type: nlopt}
