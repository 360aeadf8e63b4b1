# trajlab_core: status, grid maps and their readers, distance field, generators,
# trajectories and metrics. Kept free of heavy headers (no Ceres, no CLI11).
if(TRAJLAB_SANITIZE)
  set(TRAJLAB_SANITIZED_BOOL true)
else()
  set(TRAJLAB_SANITIZED_BOOL false)
endif()
configure_file(build_info.cc.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc @ONLY)

add_library(trajlab_core STATIC
  status.cc
  deadline.cc
  grid_map.cc
  ${CMAKE_CURRENT_BINARY_DIR}/build_info.cc
)
target_link_libraries(trajlab_core PUBLIC Eigen3::Eigen)

# Map readers (MovingAI .map/.scen, ROS map_server YAML + PGM) and the LoadMap dispatcher.
target_sources(trajlab_core PRIVATE
  map_io/read_result.cc
  map_io/movingai_map.cc
  map_io/pgm_image.cc
  map_io/ros_map.cc
  map_io/load_map.cc
)
target_link_libraries(trajlab_core PRIVATE ${TRAJLAB_YAML_TARGET})

# Exact distance field, robot-footprint inflation and the seeded home generator.
target_sources(trajlab_core PRIVATE
  distance_field.cc
  footprint_clearance.cc
  inflation.cc
  home_generator.cc
)

# Kinematic limits shared by time allocation, corridor and formulations.
target_sources(trajlab_core PRIVATE
  kinematic_limits.cc
)

# Config trees with provenance (file:line), include merging, typed reading and the schema
# that generates docs/configs.md.
target_sources(trajlab_core PRIVATE
  config/config_value.cc
  config/config_reader.cc
)

# Trajectories: piecewise polynomial (paper eq. 1), Bezier segments and trajectories with the
# exact Bernstein <-> monomial conversion (eqs. 5-6), and the overshoot metric.
target_sources(trajlab_core PRIVATE
  polynomial_trajectory.cc
  bezier.cc
  bezier_trajectory.cc
  overshoot.cc
)

# The paper's smoothness figures: steep turns of a path, smooth turns of a trajectory.
target_sources(trajlab_core PRIVATE turn_metrics.cc)

# Safety corridors as data (paper §2.3): the chain of free boxes that frontends generate and
# the bezier_corridor formulation consumes, so neither stage includes the other.
target_sources(trajlab_core PRIVATE corridor.cc)

# Verification of produced trajectories: exact (Bernstein hulls) and sampled checks (issue 5).
target_sources(trajlab_core PRIVATE trajectory_verification.cc)
