// The trajectory formulations by registered name (config `formulation: {type: ...}`): an
// explicit table (core/registry.h) whose factories read each type's own keys.
#pragma once

#include "core/registry.h"
#include "solvers/formulation/trajectory_formulation.h"

namespace trajlab {

// min_snap, bezier_corridor (and whatever user code adds).
Registry<TrajectoryFormulation>& FormulationRegistry();

}  // namespace trajlab
