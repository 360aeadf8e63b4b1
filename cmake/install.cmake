# cmake --install <build> --prefix P (layout in docs/building.md):
#   P/bin/trajlab                          the tool
#   P/lib/libtrajlab_*.a                   the libraries below the tool (layers ground → pipeline)
#   P/include/trajlab/<layer>/….h          their headers, included as "core/grid_map.h"
#   P/lib/cmake/trajlab/                   the CMake package (find_package(trajlab CONFIG))
#   P/share/trajlab/configs/               configs/ (paper.yaml, ablations/, suites/, …)
#   P/lib/python3/dist-packages/trajlab/   the Python package (bench/python/CMakeLists.txt)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The libraries an out-of-tree project builds on, and what each is called there.
set(TRAJLAB_EXPORTED_LIBRARIES
  trajlab_core core
  trajlab_corridor corridor
  trajlab_frontends frontends
  trajlab_timealloc timealloc
  trajlab_qp qp
  trajlab_qp_backends qp_backends
  trajlab_qp_registry qp_registry
  trajlab_formulations formulations
  trajlab_timing timing
  trajlab_pipeline pipeline)
set(trajlab_export_targets)
while(TRAJLAB_EXPORTED_LIBRARIES)
  list(POP_FRONT TRAJLAB_EXPORTED_LIBRARIES target export_name)
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${export_name})
  list(APPEND trajlab_export_targets ${target})
endwhile()
# Every library includes from the repository root; installed, that root is include/trajlab.
target_include_directories(trajlab_core INTERFACE
                           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/trajlab>)

# trajlab::trajlab: everything up to the pipeline in one name.
add_library(trajlab_everything INTERFACE)
target_link_libraries(trajlab_everything INTERFACE trajlab_pipeline)
set_target_properties(trajlab_everything PROPERTIES EXPORT_NAME trajlab)

install(TARGETS ${trajlab_export_targets} trajlab_everything EXPORT trajlabTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS trajlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(layer IN ITEMS core frontends timealloc solvers bench/pipeline)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${layer}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/trajlab/${layer}
          FILES_MATCHING PATTERN "*.h")
endforeach()
set(TRAJLAB_INSTALL_CONFIGDIR ${CMAKE_INSTALL_DATADIR}/trajlab/configs)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/configs/ DESTINATION ${TRAJLAB_INSTALL_CONFIGDIR})

set(TRAJLAB_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/trajlab)
install(EXPORT trajlabTargets NAMESPACE trajlab:: DESTINATION ${TRAJLAB_CMAKE_DIR})
configure_package_config_file(cmake/trajlabConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/trajlabConfig.cmake
                              INSTALL_DESTINATION ${TRAJLAB_CMAKE_DIR}
                              PATH_VARS TRAJLAB_INSTALL_CONFIGDIR)
# 0.x: a minor release may break the interfaces, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/trajlabConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/trajlabConfig.cmake
              ${PROJECT_BINARY_DIR}/trajlabConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/trajlabDependencies.cmake
        DESTINATION ${TRAJLAB_CMAKE_DIR})
