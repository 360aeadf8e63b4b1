# The trajlab command-line tool and the Google Benchmark programs.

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
set_property(SOURCE commands/qp_bench_command.cc APPEND PROPERTY COMPILE_DEFINITIONS
             TRAJLAB_MAROS_DIR="${PROJECT_SOURCE_DIR}/tests/data/maros_meszaros")
target_link_libraries(trajlab_commands PUBLIC trajlab_qp_registry trajlab_formulations
                      trajlab_corridor trajlab_frontends trajlab_timealloc)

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
  runner/sweep_runner.cc
)
# GCC 12 reports -Wmaybe-uninitialized inside libstdc++'s <regex> (std::function state of the
# NFA) when compiling with the sanitizer flags: a false positive, silenced for this file only.
if(TRAJLAB_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(runner/run_filter.cc PROPERTIES
                              COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
target_link_libraries(trajlab_runner PUBLIC trajlab_pipeline nlohmann_json::nlohmann_json
                      Threads::Threads)
target_sources(trajlab_commands PRIVATE commands/bench_command.cc commands/report_command.cc)
target_link_libraries(trajlab_commands PUBLIC trajlab_runner)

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
  target_link_libraries(qp_benchmark PRIVATE trajlab_commands trajlab_formulations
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
