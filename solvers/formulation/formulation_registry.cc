#include "solvers/formulation/formulation_registry.h"

#include <memory>

#include "solvers/formulation/bezier_corridor_formulation.h"
#include "solvers/formulation/min_snap_formulation.h"

namespace trajlab {

Registry<TrajectoryFormulation>& FormulationRegistry() {
  static Registry<TrajectoryFormulation> registry(
      "trajectory formulation",
      {
          {"min_snap", "minimum snap through the waypoints (paper §2.2)",
           [](ConfigReader& r) {
             return std::make_unique<MinSnapTrajectoryFormulation>(ReadMinSnapOptions(r));
           }},
          {"bezier_corridor", "Bezier control points in the corridor, within the limits (§2.3)",
           [](ConfigReader& r) {
             return std::make_unique<BezierCorridorTrajectoryFormulation>(
                 ReadBezierCorridorOptions(r));
           }},
      });
  return registry;
}

}  // namespace trajlab
