# 500 runs for the sweep throughput benchmark (bench/tools/sweep_throughput.sh,
# docs/cluster.md): the paper configuration (ipm) and the admm backend on five generated
# simple homes, 50 random queries each: 2 × 5 × 50 = 500 runs, whose costs differ ~10×.
name: throughput_500
maps:
  - name: simple_home
    generator: {obstacle_count: 24, width_m: 10, height_m: 10, resolution: 0.05}
    seeds: [1, 2, 3, 4, 5]
queries:
  random: {count: 50, seed: 2026, min_distance: 3.0}
variants:
  - config: ../paper.yaml
  - config: ../ablations/qp_admm.yaml
