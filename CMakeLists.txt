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

# Our own code builds warning-free; third-party headers come in through imported targets,
# whose include directories CMake marks as SYSTEM, so their warnings stay silent.
add_compile_options(-Wall -Wextra)
if(TRAJLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# ---------------------------------------------------------------- dependencies
# Debian 12 packages only (installed by scripts/install-deps.sh); see docs/building.md.
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
if(TARGET yaml-cpp::yaml-cpp)
  set(TRAJLAB_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(TRAJLAB_YAML_TARGET yaml-cpp)  # yaml-cpp 0.7 exports an un-namespaced target
endif()
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 2.1 REQUIRED)

# Two NLoptConfig.cmake files exist (C and C++); sort so the C++ one wins deterministically.
set(CMAKE_FIND_PACKAGE_SORT_ORDER NATURAL)
set(CMAKE_FIND_PACKAGE_SORT_DIRECTION DEC)
find_package(NLopt 2.7 CONFIG REQUIRED)
unset(CMAKE_FIND_PACKAGE_SORT_ORDER)
unset(CMAKE_FIND_PACKAGE_SORT_DIRECTION)
if(TARGET NLopt::nlopt_cxx)
  set(TRAJLAB_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  set(TRAJLAB_NLOPT_TARGET NLopt::nlopt)
endif()

# Ipopt 3.11 ships only a pkg-config file.
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt>=3.11)

# Ceres' config may itself define SuiteSparse:: targets, so find it first and guard ours.
find_package(Ceres 2.1 REQUIRED)

# SuiteSparse 5.12 has neither a CMake config nor .pc files: find each component by hand.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
foreach(_ss IN ITEMS suitesparseconfig amd cholmod ldl umfpack)
  string(TOUPPER "${_ss}" _SS)
  find_library(SUITESPARSE_${_SS}_LIBRARY NAMES ${_ss} REQUIRED)
  if(NOT TARGET SuiteSparse::${_SS})
    add_library(SuiteSparse::${_SS} UNKNOWN IMPORTED)
    set_target_properties(SuiteSparse::${_SS} PROPERTIES
      IMPORTED_LOCATION "${SUITESPARSE_${_SS}_LIBRARY}"
      INTERFACE_INCLUDE_DIRECTORIES "${SUITESPARSE_INCLUDE_DIR}")
  endif()
endforeach()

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
