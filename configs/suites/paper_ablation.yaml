# The paper's configuration against its ablations (configs/ablations/) on the generated
# paper environments (§3: a simple home with 24 obstacles and a complex one with 49, both
# 10 m x 10 m at 0.05 m, seeded stand-ins for the paper's Gmapping maps) and on
# turtlebot3_world, with random reachable queries. Format: docs/benchmarks.md.
#
#   trajlab bench configs/suites/paper_ablation.yaml --out results/paper_ablation --jobs 2
name: paper_ablation
repeats: 1

# Queries: 5 random pairs per map, at least 3 m apart, free and reachable on the map
# inflated by the robot radius (0.2 m); the generated homes add their across-home query
# (first room to last, the query of tests/pipeline and the corridor benchmark) first.
maps:
  - name: simple_home
    generator: {width_m: 10.0, height_m: 10.0, resolution: 0.05, obstacle_count: 24}
    seeds: [1]
    queries: {across_home: true, random: {count: 5, seed: 2026, min_distance: 3.0}}
  - name: complex_home
    generator: {width_m: 10.0, height_m: 10.0, resolution: 0.05, obstacle_count: 49}
    seeds: [1]
    queries: {across_home: true, random: {count: 5, seed: 2026, min_distance: 3.0}}
  - file: ../../tests/data/rosmaps/turtlebot3_world/map.yaml

queries:
  random: {count: 5, seed: 2026, min_distance: 3.0}

variants:
  - config: ../paper.yaml
  - config: ../ablations/uniform_timealloc.yaml
  - config: ../ablations/min_snap_waypoints.yaml
  - config: ../ablations/search_jps.yaml
  - config: ../ablations/search_theta_star.yaml
  - config: ../ablations/qp_ipopt.yaml
  - config: ../ablations/qp_admm.yaml
  - config: ../ablations/qp_ipm_implicated_retry.yaml
  - config: ../ablations/qp_nlopt.yaml
  - config: ../ablations/qp_ceres.yaml
  - config: ../ablations/timeopt_scale_retry.yaml
  - config: ../ablations/timeopt_scale_retry_uniform.yaml
  - config: ../ablations/timeopt_min_time.yaml
  - config: ../ablations/timeopt_min_time_uniform.yaml
  - config: ../ablations/pieces.yaml
  - config: ../ablations/limits_euclidean.yaml
  - config: ../fast.yaml
  - config: ../ablations/fast_axis.yaml
