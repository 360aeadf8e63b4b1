#include "bench/python/planning_bindings.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "bench/pipeline/pipeline.h"
#include "bench/pipeline/plan_json.h"
#include "bench/python/config_conversion.h"
#include "bench/python/trajectory_bindings.h"
#include "core/map_io/load_map.h"

namespace py = pybind11;

namespace trajlab::python {
namespace {

// An occupancy array [row = y, column = x] of 0 (free), 1 (occupied), 2 (unknown), or of
// bools (true = occupied), as a GridMap.
GridMap GridMapFromArray(const py::array& occupancy, double resolution,
                         const Eigen::Vector2d& origin) {
  if (occupancy.ndim() != 2) {
    throw std::invalid_argument("occupancy must be a 2-D array [y, x], got " +
                                std::to_string(occupancy.ndim()) + " dimensions");
  }
  if (!(resolution > 0.0)) throw std::invalid_argument("resolution must be > 0");
  const auto cells = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(
      occupancy);
  if (!cells) throw std::invalid_argument("occupancy must hold integers 0, 1, 2 or bools");
  const int height = static_cast<int>(cells.shape(0));
  const int width = static_cast<int>(cells.shape(1));
  GridMap map(width, height, resolution, origin);
  const auto view = cells.unchecked<2>();
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const std::uint8_t value = view(y, x);
      if (value > 2) {
        throw std::invalid_argument("occupancy[" + std::to_string(y) + ", " + std::to_string(x) +
                                    "] = " + std::to_string(value) +
                                    ": expected 0 (free), 1 (occupied) or 2 (unknown)");
      }
      map.Set({x, y}, static_cast<Occupancy>(value));
    }
  }
  return map;
}

// The map's cells as a read-only [y, x] uint8 view that keeps `owner` alive (no copy).
py::array OccupancyView(const GridMap& map, py::handle owner) {
  py::array_t<std::uint8_t> view({map.height(), map.width()},
                                 reinterpret_cast<const std::uint8_t*>(map.cells().data()), owner);
  py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
  return std::move(view);
}

Eigen::Matrix2Xd PointsMatrix(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Matrix2Xd out(2, points.size());
  for (std::size_t i = 0; i < points.size(); ++i) out.col(i) = points[i];
  return out;
}

Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> CellsMatrix(const std::vector<Cell>& cells) {
  Eigen::Matrix<int, Eigen::Dynamic, 2, Eigen::RowMajor> out(cells.size(), 2);
  for (std::size_t i = 0; i < cells.size(); ++i) out.row(i) << cells[i].x, cells[i].y;
  return out;
}

// Corridor boxes as rows [min_x, min_y, max_x, max_y] (m).
Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> BoxesMatrix(const PlanResult& r) {
  const std::vector<Eigen::AlignedBox2d>& boxes = r.corridor.corridor.boxes;
  Eigen::Matrix<double, Eigen::Dynamic, 4, Eigen::RowMajor> out(boxes.size(), 4);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    out.row(i) << boxes[i].min().x(), boxes[i].min().y(), boxes[i].max().x(), boxes[i].max().y();
  }
  return out;
}

py::object PlanJsonSection(const PlanResult& r, const char* key) {
  return JsonToPython(PlanResultToJson(r)[key].dump());
}

}  // namespace

void BindPlanning(py::module_& m) {
  py::class_<GridMap>(m, "GridMap", "An occupancy grid (0 free, 1 occupied, 2 unknown).")
      .def(py::init(&GridMapFromArray), py::arg("occupancy"), py::arg("resolution") = 1.0,
           py::arg("origin") = Eigen::Vector2d::Zero(),
           "From a 2-D array indexed [y, x]; origin is the world position of cell (0, 0)'s "
           "lower-left corner, in metres.")
      .def_property_readonly("width", &GridMap::width)
      .def_property_readonly("height", &GridMap::height)
      .def_property_readonly("resolution", &GridMap::resolution)
      .def_property_readonly("origin", &GridMap::origin)
      .def_property_readonly(
          "occupancy", [](py::object self) { return OccupancyView(self.cast<const GridMap&>(), self); },
          "Read-only [y, x] uint8 view of the cells (no copy).")
      .def("cell_center", [](const GridMap& map, int x, int y) { return map.CellCenter({x, y}); })
      .def("world_to_cell", [](const GridMap& map, const Eigen::Vector2d& p) {
        const Cell c = map.WorldToCell(p);
        return py::make_tuple(c.x, c.y);
      });

  m.def(
      "load_map",
      [](const std::string& path) {
        LoadMapOptions options;
        options.ros.keep_unknown = true;  // the config's map.unknown decides (as trajlab plan)
        ReadResult<GridMap> loaded = LoadMap(path, options);
        if (loaded.status != Status::kSuccess) throw std::invalid_argument(loaded.message);
        return std::move(loaded.value);
      },
      py::arg("path"), "A ROS map_server .yaml or a MovingAI .map, read as `trajlab plan` does.");

  py::class_<PreparedMap>(m, "PreparedMap", "A map made ready for planning (Pipeline.prepare).")
      .def_readonly("map", &PreparedMap::map)
      .def_readonly("inflated", &PreparedMap::inflated)
      .def_readonly("time_s", &PreparedMap::time_s);

  py::class_<PlanResult>(m, "PlanResult", "What the stages of one Pipeline.plan call returned.")
      .def_property_readonly("status", [](const PlanResult& r) { return ToString(r.status); })
      .def_property_readonly("ok", [](const PlanResult& r) { return r.status == Status::kSuccess; })
      .def_readonly("message", &PlanResult::message)
      .def_readonly("failed_stage", &PlanResult::failed_stage)
      .def_readonly("verification_passed", &PlanResult::verification_passed)
      .def_readonly("total_time_s", &PlanResult::total_time_s)
      .def_property_readonly("stages", [](const PlanResult& r) { return PlanJsonSection(r, "stages"); },
                             "{stage: {type, ran, status, message, time_s}}")
      .def_property_readonly("metrics", [](const PlanResult& r) { return PlanJsonSection(r, "metrics"); },
                             "The metrics as `trajlab plan` writes them to metrics.json (NaN → None).")
      .def_property_readonly("verification",
                             [](const PlanResult& r) { return PlanJsonSection(r, "verification"); })
      .def("to_json", [](const PlanResult& r) { return JsonToPython(PlanResultToJson(r).dump()); },
           "The whole result as metrics.json holds it (without the config, map and build keys).")
      .def_property_readonly(
          "trajectory",
          [](const PlanResult& r) -> py::object {
            if (!r.has_trajectory()) return py::none();
            return py::cast(r.trajectory);
          })
      .def_property_readonly("durations", [](const PlanResult& r) {
        return Eigen::Map<const Eigen::VectorXd>(r.durations.data(), r.durations.size()).eval();
      })
      .def_property_readonly(
          "control_points",
          [](const PlanResult& r) -> py::object {
            if (r.control_points.empty()) return py::none();
            return ControlPointsArray(r.control_points);
          },
          "[segment, dimension, index] array of the Bernstein control points (bezier_corridor), "
          "else None.")
      .def_property_readonly("corridor_boxes", &BoxesMatrix,
                             "Rows [min_x, min_y, max_x, max_y] in metres (none without a corridor).")
      .def_property_readonly("path_cells", [](const PlanResult& r) { return CellsMatrix(r.search.cells); })
      .def_property_readonly("path", [](const PlanResult& r) {
        return PointsMatrix(r.search.waypoints).transpose().eval();
      }, "The search path's cell centres, rows [x, y] in metres.")
      .def_property_readonly("waypoints", [](const PlanResult& r) {
        return PointsMatrix(r.simplified.waypoints).transpose().eval();
      }, "The simplified waypoints, rows [x, y] in metres.")
      .def_property_readonly("segment_points", [](const PlanResult& r) {
        return r.segment_points.transpose().eval();
      }, "Time allocation's input, rows [x, y] (min_snap: start, inner waypoints, goal).")
      .def_property_readonly("dense_path_cells",
                             [](const PlanResult& r) { return CellsMatrix(r.dense_path); })
      .def("__repr__", [](const PlanResult& r) {
        return "<trajlab.PlanResult " + std::string(ToString(r.status)) +
               (r.failed_stage.empty() ? "" : " at " + r.failed_stage) + ">";
      });

  py::class_<Pipeline>(m, "Pipeline", "The configured planner (a config file path or dict).")
      .def(py::init([](const py::object& config) {
             return Pipeline::FromConfig(ConfigFromPython(config, "<dict>"));
           }),
           py::arg("config"))
      .def_property_readonly("name", [](const Pipeline& p) { return p.config().name; })
      .def_property_readonly("config_text", [](const Pipeline& p) { return p.config().flow_text; },
                             "The merged config as YAML flow text.")
      .def("prepare", &Pipeline::Prepare, py::arg("map"), py::call_guard<py::gil_scoped_release>(),
           "Resolve unknown cells, inflate, distance field.")
      .def(
          "plan",
          [](const Pipeline& p, const PreparedMap& prepared, const Eigen::Vector2d& start,
             const Eigen::Vector2d& goal) { return p.Plan(prepared, start, goal); },
          py::arg("prepared"), py::arg("start"), py::arg("goal"),
          py::call_guard<py::gil_scoped_release>(),
          "One query (world metres). A planning failure is a result status, not an exception.");
}

}  // namespace trajlab::python
