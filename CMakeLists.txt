cmake_minimum_required(VERSION 3.18)
project(trajlab VERSION 0.1.0 LANGUAGES C CXX)

# ---------------------------------------------------------------- build settings
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TRAJLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TRAJLAB_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TRAJLAB_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(TRAJLAB_PYTHON "Build the trajlab Python module (pybind11; not with TRAJLAB_SANITIZE)" ON)
# The static libraries are linked into the Python extension module (bench/python/), a shared
# object, so their code must be position independent; the sanitizer tree builds no module.
if(TRAJLAB_PYTHON AND NOT TRAJLAB_SANITIZE)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()
option(TRAJLAB_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; scripts/fuzz.sh)" OFF)

# Our own code builds warning-free; third-party headers come in through imported targets,
# whose include directories CMake marks as SYSTEM, so their warnings stay silent.
add_compile_options(-Wall -Wextra)
if(TRAJLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()
if(TRAJLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TRAJLAB_FUZZ needs clang (libFuzzer), e.g. -DCMAKE_CXX_COMPILER=clang++-14")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------- dependencies
# Debian 12 packages only (installed by scripts/install-deps.sh); see docs/building.md.
find_package(PkgConfig REQUIRED)
# The libraries' own dependencies: the same file is installed with the CMake package, whose
# trajlabConfig.cmake finds them again for the exported targets (cmake/install.cmake).
include(cmake/trajlabDependencies.cmake)
find_package(CLI11 2.1 REQUIRED)

# MPI is optional: without it `trajlab bench --mpi` says so and exits 2 (docs/cluster.md).
option(TRAJLAB_MPI "Build trajlab bench --mpi when MPI is found" ON)
set(TRAJLAB_WITH_MPI OFF)
if(TRAJLAB_MPI)
  set(MPI_CXX_SKIP_MPICXX ON)  # the C API only, not the deprecated C++ bindings
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(TRAJLAB_WITH_MPI ON)
    message(STATUS "trajlab: MPI ${MPI_CXX_VERSION} found: trajlab bench --mpi is built")
  endif()
endif()
if(NOT TRAJLAB_WITH_MPI)
  message(STATUS "trajlab: no MPI (libopenmpi-dev) or TRAJLAB_MPI=OFF: trajlab bench --mpi is "
                 "not built")
endif()

if(TRAJLAB_BUILD_TESTS)
  find_package(GTest 1.12 REQUIRED)
  enable_testing()
  include(GoogleTest)
endif()
if(TRAJLAB_BUILD_BENCHMARKS)
  find_package(benchmark 1.7 REQUIRED)
endif()

# Version and git hash for the benchmark rows' metadata.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE TRAJLAB_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT TRAJLAB_GIT_HASH)
  set(TRAJLAB_GIT_HASH "unknown")
endif()
# Re-configure when HEAD moves (a commit or checkout rewrites .git/HEAD or the branch's ref
# file), so that an incremental build never reports an old hash in its rows.
execute_process(COMMAND git rev-parse --absolute-git-dir
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE TRAJLAB_GIT_DIR OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
execute_process(COMMAND git symbolic-ref -q HEAD
                WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
                OUTPUT_VARIABLE TRAJLAB_GIT_REF OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
foreach(git_file "HEAD" "${TRAJLAB_GIT_REF}" "packed-refs")
  if(TRAJLAB_GIT_DIR AND git_file AND EXISTS "${TRAJLAB_GIT_DIR}/${git_file}")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
                 "${TRAJLAB_GIT_DIR}/${git_file}")
  endif()
endforeach()

# ---------------------------------------------------------------- the project
# Every target includes from the repository root: #include "core/grid_map.h".
include_directories(${CMAKE_CURRENT_SOURCE_DIR})

add_subdirectory(core)
add_subdirectory(frontends)
add_subdirectory(timealloc)
add_subdirectory(solvers)
add_subdirectory(bench)
if(TRAJLAB_BUILD_TESTS)
  add_subdirectory(tests)
endif()

# cmake --install: libraries, headers, the tool, configs, the Python package and the
# exported CMake package trajlab (docs/building.md, docs/extending.md).
include(cmake/install.cmake)
if(TRAJLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
