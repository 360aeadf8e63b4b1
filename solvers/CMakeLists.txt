# trajlab_qp: the QP problem form, residuals and the backends.
add_library(trajlab_qp STATIC
  qp/qp_problem.cc
  qp/qp_settings.cc
  qp/qp_solver.cc
  qp/qp_report.cc
  qp/convexity_check.cc
  qp/quasidefinite_ldl.cc
  qp/admm_options.cc
  qp/admm_solver.cc
  qp/ipm_options.cc
  qp/ipm_solver.cc
  qp/row_folding.cc
  qp/internal/certificates.cc
  qp/internal/folded_kkt_system.cc
  qp/internal/ruiz_scaling.cc
  qp/internal/solution_polishing.cc
  qp/internal/sparse_kernels.cc
  qp/equality_projection.cc
  qp/qp_json.cc
  qp/qps_reader.cc
)
target_link_libraries(trajlab_qp PUBLIC trajlab_core Eigen3::Eigen)
target_link_libraries(trajlab_qp PRIVATE SuiteSparse::LDL SuiteSparse::AMD
                      SuiteSparse::SUITESPARSECONFIG nlohmann_json::nlohmann_json)

# trajlab_qp_registry: the name -> backend table (qp_registry.h). A library of its own so that
# it can link every backend library (trajlab_qp_backends too) without the backends depending
# on it.
add_library(trajlab_qp_registry STATIC qp/qp_registry.cc)
target_link_libraries(trajlab_qp_registry PUBLIC trajlab_qp PRIVATE trajlab_qp_backends)

# trajlab_qp_backends: the ipopt, nlopt and ceres QP backends. Their libraries are PRIVATE and
# their headers stay in the .cc files: the public headers expose only factories and Options.
add_library(trajlab_qp_backends STATIC
  qp/qp_row_split.cc
  qp/internal/pass_through_options.cc
  qp/internal/ipopt_pass_through.cc
  qp/ipopt_options.cc
  qp/ipopt_solver.cc
  qp/internal/nlopt_pass_through.cc
  qp/nlopt_options.cc
  qp/nlopt_solver.cc
  qp/internal/ceres_pass_through.cc
  qp/ceres_options.cc
  qp/ceres_solver.cc
)
target_link_libraries(trajlab_qp_backends PUBLIC trajlab_qp)
target_link_libraries(trajlab_qp_backends PRIVATE PkgConfig::IPOPT ${TRAJLAB_NLOPT_TARGET}
                      Ceres::ceres)

# Backend `kkt` (issue 3): direct solve of equality-only QPs (UMFPACK LU + refinement).
target_sources(trajlab_qp PRIVATE qp/kkt_options.cc qp/kkt_solver.cc)
target_link_libraries(trajlab_qp PRIVATE SuiteSparse::UMFPACK)

# trajlab_formulations: trajectory formulations that build QPs (min_snap, issue 3) and the
# banded min_snap fast path.
add_library(trajlab_formulations STATIC
  formulation/min_snap.cc
  formulation/min_snap_banded.cc
)
target_link_libraries(trajlab_formulations PUBLIC trajlab_qp trajlab_core Eigen3::Eigen)

# Formulation `bezier_corridor` (paper §2.3, eqs. 5-12) and its build-solve-retry driver
# (issue 5).
target_sources(trajlab_formulations PRIVATE
  formulation/constraint_row.cc
  formulation/limit_polygon.cc
  formulation/corridor_pieces.cc
  formulation/bezier_corridor.cc
  formulation/corridor_trajectory_optimizer.cc
)

# Time optimisation (docs/time_optimization.md): the durations of the final trajectory, every
# accepted iterate a feasible solve of the formulation.
add_library(trajlab_timing STATIC
  timing/time_optimizer.cc
  timing/time_optimizers.cc
  timing/limit_slack.cc
  timing/time_optimizer_registry.cc
)
target_link_libraries(trajlab_timing PUBLIC trajlab_formulations trajlab_qp trajlab_core)

# The TrajectoryFormulation interface, its two types and their registry (docs/extending.md).
target_sources(trajlab_formulations PRIVATE
  formulation/trajectory_formulation.cc
  formulation/min_snap_formulation.cc
  formulation/bezier_corridor_formulation.cc
  formulation/formulation_registry.cc
)
