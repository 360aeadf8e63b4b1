# GoogleTest suites; tests find their data through TRAJLAB_TEST_DATA_DIR.
set(TRAJLAB_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

function(trajlab_add_test name)
  add_executable(${name} ${ARGN})
  target_compile_definitions(${name} PRIVATE TRAJLAB_TEST_DATA_DIR="${TRAJLAB_TEST_DATA_DIR}")
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

trajlab_add_test(core_test core/status_test.cc core/grid_map_test.cc core/config_test.cc
  core/turn_metrics_test.cc core/deadline_test.cc)
target_link_libraries(core_test PRIVATE trajlab_core)

trajlab_add_test(cli_test bench/arg_parsing_test.cc)
target_link_libraries(cli_test PRIVATE trajlab_commands)

trajlab_add_test(corridor_test frontends/corridor_test.cc)
target_link_libraries(corridor_test PRIVATE trajlab_corridor)

trajlab_add_test(map_io_test core/movingai_map_test.cc core/ros_map_test.cc)
target_link_libraries(map_io_test PRIVATE trajlab_core)

trajlab_add_test(field_test core/distance_field_test.cc core/home_generator_test.cc
  core/footprint_test.cc)
target_link_libraries(field_test PRIVATE trajlab_core)

trajlab_add_test(qp_test qp/maros_meszaros_test.cc qp/admm_test.cc qp/ipm_test.cc qp/qp_validation_test.cc
                 qp/qps_reader_test.cc qp/qp_json_test.cc qp/quasidefinite_ldl_test.cc
                 qp/qp_test_support.cc qp/equality_projection_test.cc qp/qp_options_test.cc
                 qp/qp_report_test.cc qp/convexity_check_test.cc)
target_link_libraries(qp_test PRIVATE trajlab_qp_problems trajlab_qp_registry trajlab_qp
                      trajlab_formulations nlohmann_json::nlohmann_json Threads::Threads)

# `trajlab qp` end to end: the only QP suite that needs the command-line code.
trajlab_add_test(qp_command_test qp/qp_command_test.cc)
target_link_libraries(qp_command_test PRIVATE trajlab_commands trajlab_qp
                      nlohmann_json::nlohmann_json)

trajlab_add_test(timealloc_test timealloc/profile_allocators_test.cc timealloc/allocators_test.cc
                            timealloc/refine_allocator_test.cc timealloc/refine_min_snap_test.cc
                            bench/timealloc_command_test.cc)
target_link_libraries(timealloc_test PRIVATE trajlab_timealloc trajlab_commands
                      trajlab_formulations)

trajlab_add_test(qp_backends_test qp/qp_backends_test.cc qp/qp_backends_maros_test.cc
                 qp/qp_backends_test_util.cc qp/qp_test_support.cc qp/qp_agreement_test.cc
                 qp/qp_backend_options_test.cc)
target_link_libraries(qp_backends_test PRIVATE trajlab_qp_backends trajlab_qp)

trajlab_add_test(trajectory_test core/polynomial_trajectory_test.cc core/bezier_test.cc
                 core/overshoot_test.cc)
target_link_libraries(trajectory_test PRIVATE trajlab_core)

trajlab_add_test(min_snap_test formulation/min_snap_test.cc qp/kkt_solver_test.cc
                 bench/minsnap_command_test.cc)
target_link_libraries(min_snap_test PRIVATE trajlab_formulations trajlab_qp trajlab_core
                      trajlab_commands nlohmann_json::nlohmann_json)

trajlab_add_test(search_test frontends/search_test.cc bench/search_command_test.cc)
target_link_libraries(search_test PRIVATE trajlab_frontends trajlab_commands)

trajlab_add_test(bezier_corridor_test formulation/bezier_corridor_test.cc
                 formulation/euclidean_limits_test.cc formulation/corridor_pieces_test.cc)
target_link_libraries(bezier_corridor_test PRIVATE trajlab_formulations trajlab_timing trajlab_qp_backends
                      trajlab_corridor trajlab_frontends trajlab_timealloc trajlab_commands)

# The config-driven pipeline, its JSON/CSV output and `trajlab plan` / `config-schema` (issue 7).
trajlab_add_test(pipeline_test pipeline/pipeline_config_test.cc pipeline/pipeline_test.cc
                 pipeline/plan_command_test.cc pipeline/extension_test.cc
                 pipeline/footprint_pipeline_test.cc)
target_compile_definitions(pipeline_test PRIVATE TRAJLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(pipeline_test PRIVATE trajlab_pipeline trajlab_commands)

# Suites, the sweep runner and the report: `trajlab bench` / `trajlab report` (issue 7).
trajlab_add_test(bench_runner_test bench/suite_test.cc bench/sweep_test.cc bench/run_filter_test.cc
                 bench/shard_merge_test.cc)
target_compile_definitions(bench_runner_test PRIVATE TRAJLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(bench_runner_test PRIVATE trajlab_runner trajlab_commands)

# The dashboard (`trajlab report --html`, issue 16): aggregates, saved trajectories, bad input,
# the page of a small sweep; and the page in headless Debian chromium (selenium, /usr/bin/python3).
trajlab_add_test(dashboard_test bench/dashboard_test.cc)
target_compile_definitions(dashboard_test PRIVATE TRAJLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(dashboard_test PRIVATE trajlab_runner trajlab_commands)
add_test(NAME dashboard_browser
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench/dashboard_browser_test.py
                 --trajlab $<TARGET_FILE:trajlab> --source-dir ${PROJECT_SOURCE_DIR}
                 --work-dir ${CMAKE_CURRENT_BINARY_DIR}/dashboard_browser
                 --screenshots ${CMAKE_CURRENT_BINARY_DIR}/dashboard_browser/screenshots)
set_tests_properties(dashboard_browser PROPERTIES TIMEOUT 120)

# A sweep of the real `trajlab bench` killed with SIGKILL at random moments and resumed
# (issue 19).
trajlab_add_test(kill_resume_test bench/kill_resume_test.cc)
target_compile_definitions(kill_resume_test PRIVATE TRAJLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           TRAJLAB_TOOL="$<TARGET_FILE:trajlab>")
target_link_libraries(kill_resume_test PRIVATE trajlab_runner nlohmann_json::nlohmann_json)
add_dependencies(kill_resume_test trajlab)

# `trajlab reproduce paper` (issue 8): the reproduction, its data files and the paper's claims
# it confirms (docs/reproduction.md); plots only when /usr/bin/python3 has matplotlib.
trajlab_add_test(reproduce_test bench/reproduce_test.cc)
target_compile_definitions(reproduce_test PRIVATE TRAJLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(reproduce_test PRIVATE trajlab_reproduce trajlab_commands)

# bench/tools/qp_conditioning.py (Debian's numpy, /usr/bin/python3) on a QP whose reduced
# Hessians are known in closed form: diag(1, 100) on the equality rows' null space (condition
# 100), and 100 alone once the active row x₀ ≤ 0.5 joins them (condition 1).
add_test(NAME qp_conditioning_tool
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/bench/tools/qp_conditioning.py
                 ${TRAJLAB_TEST_DATA_DIR}/qp/conditioning_closed_form.json
                 --trajlab $<TARGET_FILE:trajlab> --admm-iterations 200)
set_tests_properties(qp_conditioning_tool PROPERTIES PASS_REGULAR_EXPRESSION
  "1 inequality rows active at the optimum.*in \\[1\\.000e\\+00, 1\\.000e\\+02\\], condition 1\\.000e\\+02.*in \\[1\\.000e\\+02, 1\\.000e\\+02\\], condition 1\\.000e\\+00.*\\| success \\| 1 of 1 \\| 0 \\| 0 \\|")

# The one-way layers (docs/architecture.md): scripts/check_layers.py passes on the tree and
# rejects a small tree with one upward and one undeclared sideways include.
add_test(NAME layering_check
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layering_check PROPERTIES PASS_REGULAR_EXPRESSION "follow the layers")
add_test(NAME layering_check_rejects_violations
         COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/check_layers.py
                 ${TRAJLAB_TEST_DATA_DIR}/layering_violation)
set_tests_properties(layering_check_rejects_violations PROPERTIES
  PASS_REGULAR_EXPRESSION "core/upward.h:3: upward include.*solvers/formulation/sideways.h:3: undeclared sideways include.*2 include\\(s\\) break")

# `trajlab bench --mpi` under mpirun -np 3 on loopback (issue 18): rows equal to a --jobs 1
# sweep, and SIGKILL of a rank mid-sweep then --resume gives every run once. Not in the
# sanitizer tree: LeakSanitizer reports OpenMPI's own allocations left at exit.
if(TRAJLAB_WITH_MPI AND NOT TRAJLAB_SANITIZE)
  add_test(NAME mpi_sweep
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/bench/mpi_sweep_test.py
                   --trajlab $<TARGET_FILE:trajlab> --mpirun ${MPIEXEC_EXECUTABLE}
                   --source ${PROJECT_SOURCE_DIR})
  set_tests_properties(mpi_sweep PROPERTIES TIMEOUT 300)
endif()

# Time optimisation (solvers/timing/, docs/time_optimization.md): min_scale against a
# brute-force scan, min_time's local optimality, the one-box closed form.
trajlab_add_test(timing_test timing/time_optimizer_test.cc)
target_link_libraries(timing_test PRIVATE trajlab_timing trajlab_qp_registry trajlab_timealloc)

# The Python package (bench/python/, docs/python.md) under Debian's /usr/bin/python3 with
# pytest; only where the module is built (not in the sanitizer tree). pytest's exit status 5
# (no tests collected) is non-zero, so an empty collection fails too.
if(TARGET trajlab_python)
  add_test(NAME python_tests
           COMMAND /usr/bin/python3 -m pytest ${CMAKE_CURRENT_SOURCE_DIR}/python -q
                   -p no:cacheprovider)
  set_tests_properties(python_tests PROPERTIES TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;TRAJLAB_CLI=$<TARGET_FILE:trajlab>;TRAJLAB_SOURCE_DIR=${PROJECT_SOURCE_DIR}")

  # cmake --install into a temporary prefix, then the out-of-tree example
  # (docs/examples/custom_backend/) configured, built and run against it from a copy outside
  # the source tree, and `import trajlab` from the installed package.
  add_test(NAME installed_example
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check_installed_example.sh
                   ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR}/docs/examples/custom_backend)
  set_tests_properties(installed_example PROPERTIES TIMEOUT 600 PASS_REGULAR_EXPRESSION
    "custom_backend: custom_paper, success: -, stretched_trapezoidal called 1 time\\(s\\), counted_ipm solved [1-9][0-9]* QP\\(s\\).*verification passed.*installed trajlab imported from [^\n]*/prefix/lib/python3/dist-packages/trajlab")
endif()
