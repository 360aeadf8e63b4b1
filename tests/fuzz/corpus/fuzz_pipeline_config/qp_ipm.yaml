# The paper's configuration with trajlab's own interior-point QP backend `ipm` (docs/qp_backends.md)
# instead of admm.
include: ../paper.yaml
name: qp_ipm
qp: {type: ipm}
