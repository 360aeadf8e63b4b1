# The trajlab command-line tool and the Google Benchmark programs.

# trajlab_pipeline: the config-driven pipeline: config parsing and validation of every stage,
# Pipeline::Prepare/Plan and the JSON/CSV writers of its results. The lowest layer of bench/
# and the only library that composes the stage libraries (docs/architecture.md).
add_library(trajlab_pipeline STATIC
  pipeline/stage_options.cc
  pipeline/pipeline_config.cc
  pipeline/pipeline.cc
  pipeline/plan_json.cc
  pipeline/plan_report.cc
)
target_link_libraries(trajlab_pipeline PUBLIC trajlab_core trajlab_frontends trajlab_corridor
                      trajlab_timealloc trajlab_formulations trajlab_timing trajlab_qp_registry
                      nlohmann_json::nlohmann_json)

# The QP benchmark and test problems (bench/problems/qp_problem_set.h): the bundled
# Maros–Mészáros problems and the generated trajectory QPs, for qp-bench, qp_benchmark and the
# QP test suites (which then need no command-line code).
add_library(trajlab_qp_problems STATIC problems/qp_problem_set.cc)
set_property(SOURCE problems/qp_problem_set.cc APPEND PROPERTY COMPILE_DEFINITIONS
             TRAJLAB_MAROS_DIR="${PROJECT_SOURCE_DIR}/tests/data/maros_meszaros")
target_link_libraries(trajlab_qp_problems PUBLIC trajlab_qp
                      PRIVATE trajlab_formulations trajlab_corridor trajlab_frontends
                      trajlab_timealloc)

# Subcommand implementations (no CLI11 here: see trajlab_main.cc).
add_library(trajlab_commands STATIC
  commands/arg_parsing.cc
)
target_link_libraries(trajlab_commands PUBLIC trajlab_core nlohmann_json::nlohmann_json)

# `trajlab timealloc` (issue 6).
target_sources(trajlab_commands PRIVATE commands/timealloc_command.cc)
target_link_libraries(trajlab_commands PUBLIC trajlab_timealloc)

# `trajlab search` and `trajlab scen` (issue 2).
target_sources(trajlab_commands PRIVATE commands/search_command.cc)
target_link_libraries(trajlab_commands PUBLIC trajlab_frontends)

# `trajlab qp` (issue 4).
target_sources(trajlab_commands PRIVATE commands/qp_command.cc)
target_link_libraries(trajlab_commands PUBLIC trajlab_qp_registry)

# `trajlab qp-bench` (issue 4): the qpbenchmark-style report docs/qp_benchmark.{md,csv}.
target_sources(trajlab_commands PRIVATE commands/qp_bench_command.cc)
target_link_libraries(trajlab_commands PUBLIC trajlab_qp_registry trajlab_qp_problems)

# `trajlab corridor` (issue 5).
target_sources(trajlab_commands PRIVATE commands/corridor_command.cc)
target_link_libraries(trajlab_commands PUBLIC trajlab_frontends trajlab_corridor)

# `trajlab plan`, `trajlab config-schema` and `trajlab config-check` (issue 7).
target_sources(trajlab_commands PRIVATE commands/plan_command.cc commands/config_command.cc)
target_link_libraries(trajlab_commands PUBLIC trajlab_pipeline)

# `trajlab minsnap` (issue 3).
target_sources(trajlab_commands PRIVATE commands/minsnap_command.cc)
target_link_libraries(trajlab_commands PUBLIC trajlab_formulations)

# `trajlab reproduce paper` (issue 8): the runs, claims and figure data behind
# docs/reproduction.md; the command finds configs/paper/ and the plotting script in this tree.
add_library(trajlab_reproduce STATIC
  reproduce/reproduction_config.cc
  reproduce/paper_reproduction.cc
  reproduce/figure_data.cc
)
target_link_libraries(trajlab_reproduce PUBLIC trajlab_pipeline nlohmann_json::nlohmann_json)
target_sources(trajlab_commands PRIVATE commands/reproduce_command.cc)
set_source_files_properties(commands/reproduce_command.cc PROPERTIES
  COMPILE_DEFINITIONS TRAJLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(trajlab_commands PUBLIC trajlab_reproduce)

# The benchmark suites, the sweep runner and its report (issue 7): bench/runner/, and
# `trajlab bench` / `trajlab report`.
add_library(trajlab_runner STATIC
  runner/suite.cc
  runner/query_sampler.cc
  runner/machine_info.cc
  runner/run_row.cc
  runner/runs_file.cc
  runner/thread_pool.cc
  runner/progress.cc
  runner/statistics.cc
  runner/report.cc
  runner/run_filter.cc
  runner/shard.cc
  runner/sweep_manifest.cc
  runner/run_executor.cc
  runner/sweep_runner.cc
  runner/run_merge.cc
  runner/trajectory_record.cc
  runner/dashboard_aggregates.cc
  runner/sweep_comparison.cc
  runner/loaded_sweep.cc
  runner/html_report.cc
)
# The dashboard's page script is compiled in (a generated header holding it as a string).
file(READ runner/dashboard_page.js TRAJLAB_DASHBOARD_PAGE_JS)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS runner/dashboard_page.js)
configure_file(runner/dashboard_page_js.h.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/bench/runner/dashboard_page_js.h @ONLY)
target_include_directories(trajlab_runner PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
# GCC 12 reports -Wmaybe-uninitialized inside libstdc++'s <regex> (std::function state of the
# NFA) when compiling with the sanitizer flags: a false positive, silenced for this file only.
if(TRAJLAB_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(runner/run_filter.cc PROPERTIES
                              COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
target_link_libraries(trajlab_runner PUBLIC trajlab_pipeline nlohmann_json::nlohmann_json
                      Threads::Threads)
target_sources(trajlab_commands PRIVATE commands/bench_command.cc commands/report_command.cc
               commands/merge_command.cc)
# The dashboard's chart library (`report --html`): Plotly's cartesian bundle, installed from
# npm at the version locked in scripts/dashboard-js/ by scripts/install-deps.sh, read when a
# page is written.
set(TRAJLAB_PLOTLY_JS
    "/usr/local/share/trajlab/dashboard-js/node_modules/plotly.js-cartesian-dist-min/plotly-cartesian.min.js"
    CACHE FILEPATH "Plotly's JavaScript bundle inlined into `trajlab report --html` pages")
if(NOT EXISTS "${TRAJLAB_PLOTLY_JS}")
  message(WARNING "TRAJLAB_PLOTLY_JS: no '${TRAJLAB_PLOTLY_JS}': `trajlab report --html` will "
                  "fail until scripts/install-deps.sh has installed it")
endif()
set_property(SOURCE commands/report_command.cc APPEND PROPERTY COMPILE_DEFINITIONS
             TRAJLAB_PLOTLY_JS="${TRAJLAB_PLOTLY_JS}")
target_link_libraries(trajlab_commands PUBLIC trajlab_runner)

# `trajlab bench --mpi` (issue 18): only when CMake found MPI (top-level CMakeLists.txt).
if(TRAJLAB_WITH_MPI)
  add_library(trajlab_runner_mpi STATIC runner/mpi_world.cc runner/mpi_dispatch.cc
              runner/mpi_sweep.cc)
  target_link_libraries(trajlab_runner_mpi PUBLIC trajlab_runner MPI::MPI_CXX)
  target_link_libraries(trajlab_commands PUBLIC trajlab_runner_mpi)
  set_property(SOURCE commands/bench_command.cc APPEND PROPERTY COMPILE_DEFINITIONS
               TRAJLAB_WITH_MPI)
endif()

add_executable(trajlab trajlab_main.cc)
target_link_libraries(trajlab PRIVATE trajlab_commands CLI11::CLI11)

# Distance field, inflation and home generator timings (issue 2).
if(TRAJLAB_BUILD_BENCHMARKS)
  add_executable(field_benchmark field_benchmark.cc)
  target_link_libraries(field_benchmark PRIVATE trajlab_core benchmark::benchmark)
endif()

# admm timings on the bundled Maros–Mészáros problems and a min-snap QP with inequalities
# (issue 4).
if(TRAJLAB_BUILD_BENCHMARKS)
  add_executable(qp_benchmark qp_benchmark.cc)
  target_compile_definitions(qp_benchmark PRIVATE
    TRAJLAB_QPS_DIR="${PROJECT_SOURCE_DIR}/tests/data/maros_meszaros")
  target_link_libraries(qp_benchmark PRIVATE trajlab_qp_problems trajlab_formulations
                        trajlab_qp_backends trajlab_qp trajlab_core benchmark::benchmark)
endif()

# Path search timings on the MovingAI maps (issue 2: A* expansions/s, JPS vs A* per query).
if(TRAJLAB_BUILD_BENCHMARKS)
  add_executable(search_benchmark search_benchmark.cc)
  target_compile_definitions(search_benchmark PRIVATE
    TRAJLAB_BENCH_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data")
  target_link_libraries(search_benchmark PRIVATE trajlab_frontends benchmark::benchmark)
endif()

# Corridor generation and the bezier_corridor QP with admm and ipopt (issue 5).
if(TRAJLAB_BUILD_BENCHMARKS)
  add_executable(corridor_benchmark corridor_benchmark.cc)
  target_link_libraries(corridor_benchmark PRIVATE trajlab_formulations trajlab_corridor
                        trajlab_frontends trajlab_timealloc trajlab_qp_backends benchmark::benchmark)
endif()

# min_snap through waypoints: the kkt backend against the banded fast path (issue 3).
if(TRAJLAB_BUILD_BENCHMARKS)
  add_executable(min_snap_benchmark min_snap_benchmark.cc)
  target_link_libraries(min_snap_benchmark PRIVATE trajlab_formulations benchmark::benchmark)
endif()

# The whole paper pipeline per stage and end to end, and the sweep's --jobs 1/2 throughput
# (issue 7).
if(TRAJLAB_BUILD_BENCHMARKS)
  add_executable(pipeline_benchmark pipeline_benchmark.cc)
  target_compile_definitions(pipeline_benchmark PRIVATE TRAJLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(pipeline_benchmark PRIVATE trajlab_runner benchmark::benchmark)
endif()

# Rank 0's rows/s with stub workers, and prepare-per-rank against broadcast of a 2000 × 2000
# map (issue 18, docs/cluster.md); run under mpirun.
if(TRAJLAB_BUILD_BENCHMARKS AND TRAJLAB_WITH_MPI)
  add_executable(mpi_feed_benchmark mpi_feed_benchmark.cc)
  target_compile_definitions(mpi_feed_benchmark PRIVATE TRAJLAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_link_libraries(mpi_feed_benchmark PRIVATE trajlab_runner_mpi)
endif()

# The Python package (bench/python/, docs/python.md). Not in the sanitizer tree: an extension
# module built with ASan cannot be loaded by an unsanitized interpreter.
if(TRAJLAB_PYTHON AND NOT TRAJLAB_SANITIZE)
  add_subdirectory(python)
endif()
