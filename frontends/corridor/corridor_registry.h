// Registered corridor generators (explicit table; see core/registry.h).
#pragma once

#include "core/registry.h"
#include "frontends/corridor/corridor_generator.h"

namespace trajlab {

Registry<CorridorGenerator>& CorridorGeneratorRegistry();

}  // namespace trajlab
