# The third-party packages trajlab's libraries link (Debian 12 packages, docs/building.md).
# Included twice: by the top-level CMakeLists.txt, where a missing package is an error, and
# by the installed trajlabConfig.cmake (TRAJLAB_FINDING_PACKAGE set), where find_dependency
# reports it as "trajlab not found" instead. Static libraries carry their PRIVATE libraries
# as link dependencies ($<LINK_ONLY:…>), so those are found here too, not only the PUBLIC ones.
if(TRAJLAB_FINDING_PACKAGE)
  include(CMakeFindDependencyMacro)
endif()
macro(trajlab_dependency)
  if(TRAJLAB_FINDING_PACKAGE)
    find_dependency(${ARGN})
  else()
    find_package(${ARGN} REQUIRED)
  endif()
endmacro()

trajlab_dependency(Threads)
trajlab_dependency(PkgConfig)
trajlab_dependency(Eigen3 3.4 NO_MODULE)
trajlab_dependency(yaml-cpp 0.7)
if(TARGET yaml-cpp::yaml-cpp)
  set(TRAJLAB_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(TRAJLAB_YAML_TARGET yaml-cpp)  # yaml-cpp 0.7 exports an un-namespaced target
endif()
trajlab_dependency(nlohmann_json 3.11)

# Two NLoptConfig.cmake files exist (C and C++); sort so the C++ one wins deterministically.
set(CMAKE_FIND_PACKAGE_SORT_ORDER NATURAL)
set(CMAKE_FIND_PACKAGE_SORT_DIRECTION DEC)
trajlab_dependency(NLopt 2.7 CONFIG)
unset(CMAKE_FIND_PACKAGE_SORT_ORDER)
unset(CMAKE_FIND_PACKAGE_SORT_DIRECTION)
if(TARGET NLopt::nlopt_cxx)
  set(TRAJLAB_NLOPT_TARGET NLopt::nlopt_cxx)
else()
  set(TRAJLAB_NLOPT_TARGET NLopt::nlopt)
endif()

# Ipopt 3.11 ships only a pkg-config file.
if(NOT TARGET PkgConfig::IPOPT)
  pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt>=3.11)
endif()

# Ceres' config may itself define SuiteSparse:: targets, so find it first and guard ours.
trajlab_dependency(Ceres 2.1)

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
