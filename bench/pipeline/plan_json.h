// Machine-readable forms of a PlanResult: the JSON that `trajlab plan` writes and that the
// benchmark rows reuse (stable key names, documented in docs/pipeline.md), the trajectory as
// JSON (segments with τ-monomial coefficients and, for bezier_corridor, the control points)
// and as a sampled CSV, and the path and corridor as JSON.
//
// Numbers that were not measured are NaN in PlanMetrics and null in the JSON.
#pragma once

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "bench/pipeline/pipeline.h"

namespace trajlab {

// The whole result except the bulky geometry (see the writers below):
//   status, message, failed_stage, total_time_s, start, goal,
//   stages    {<stage>: {type, ran, status, message, time_s}} for every StageNames() entry,
//   search    {cells, length_m, expansions},  simplify {waypoints, length_m},
//   corridor  {boxes, boxes_generated},       timealloc {segments, total_duration_s,
//             time_scale, cost_evaluations},
//   qp        {backend, status, message, iterations, variables, constraints, objective,
//             primal_residual, dual_residual, duality_gap, solve_time_s, tries, time_scale,
//             lengthened_segments, infeasibility, tightest[]},
//   verification {ran, status, message, passed, failure, exact_*, sampled_*, continuity_*,
//             start_error[], end_error[]},
//   metrics   {every PlanMetrics field by its name}.
nlohmann::json PlanResultToJson(const PlanResult& result);

// {a: {b: 1}, c: [1, 2]} → {"a.b": 1, "c": [1, 2]}: one level, for tables and CSV rows.
nlohmann::json FlattenJson(const nlohmann::json& nested);

// {dimension, num_segments, total_duration_s, segments: [{index, start_time_s, duration_s,
// degree, coefficients: {x: [a_0..a_n], y: [...]}, control_points: {x: [...], y: [...]}}]}.
// Coefficients multiply τ^i with τ = (t − t_j)/T_j ∈ [0, 1] (core/polynomial_trajectory.h);
// control points only when `bezier` is given (bezier_corridor).
nlohmann::json TrajectoryToJson(const PolynomialTrajectory& trajectory,
                                const BezierTrajectory* bezier = nullptr);

// CSV with header t,x,y,vx,vy,ax,ay (s, m, m/s, m/s²), sampled every `spacing_s` seconds from
// 0, the final time always included. Needs a 2-D trajectory and spacing_s > 0; returns false
// (writing nothing) otherwise.
bool WriteTrajectoryCsv(const PolynomialTrajectory& trajectory, double spacing_s,
                        std::ostream& out);

// {start, goal, search: {type, cells, waypoints, length_m}, dense_path (cells fed to the
// corridor), simplified: {type, cells, waypoints, length_m}, segment_points}. Cells as
// [x, y] index pairs, points as [x, y] metres.
nlohmann::json PathToJson(const PlanResult& result);

// {type, boxes: [{min, max, cells: [min_x, min_y, max_x, max_y]}], boxes_generated,
// waypoints (start, junction centres, goal)}; boxes empty without a corridor.
nlohmann::json CorridorToJson(const PlanResult& result);

}  // namespace trajlab
