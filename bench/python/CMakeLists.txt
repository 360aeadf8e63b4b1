# The `trajlab` Python package: the pybind11 module _trajlab (a top-layer consumer like the
# tool) and its pure-Python helpers, assembled in <build>/python/trajlab/ so that
# PYTHONPATH=<build>/python makes `import trajlab` work from the build tree.
# Built for Debian's /usr/bin/python3 (the one with python3-numpy, -scipy and -pandas).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Interpreter the Python module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)  # pybind11-dev; uses the Python3 found above

set(TRAJLAB_PYTHON_PACKAGE_DIR ${PROJECT_BINARY_DIR}/python/trajlab)
pybind11_add_module(trajlab_python NO_EXTRAS  # no LTO or strip: quick links, usable backtraces
  module.cc
  config_conversion.cc
  trajectory_bindings.cc
  planning_bindings.cc
  solver_bindings.cc
  python_stages.cc
  bench_bindings.cc
)
set_target_properties(trajlab_python PROPERTIES
  OUTPUT_NAME _trajlab
  LIBRARY_OUTPUT_DIRECTORY ${TRAJLAB_PYTHON_PACKAGE_DIR})
target_link_libraries(trajlab_python PRIVATE trajlab_pipeline trajlab_runner)

set(TRAJLAB_PYTHON_SOURCES trajlab/__init__.py trajlab/runs.py)
foreach(file IN LISTS TRAJLAB_PYTHON_SOURCES)
  configure_file(${file} ${PROJECT_BINARY_DIR}/python/${file} COPYONLY)
endforeach()

# Installed into <prefix>/lib/python3/dist-packages, where Debian's python3 keeps packages
# (PYTHONPATH=<prefix>/lib/python3/dist-packages for a prefix other than /usr).
set(TRAJLAB_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Install folder of the trajlab Python package, relative to the prefix")
install(TARGETS trajlab_python LIBRARY DESTINATION ${TRAJLAB_PYTHON_INSTALL_DIR}/trajlab)
install(FILES ${TRAJLAB_PYTHON_SOURCES} DESTINATION ${TRAJLAB_PYTHON_INSTALL_DIR}/trajlab)
