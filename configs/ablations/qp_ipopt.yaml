# The paper's configuration with the `ipopt` QP backend instead of ipm.
include: ../paper.yaml
name: qp_ipopt
qp: {type: ipopt}
