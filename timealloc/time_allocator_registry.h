// The registered time-allocation types, by the name a config's `timealloc: {type: ...}`
// uses: uniform, equal, trapezoidal, cosine, ramp_per_segment, nfabian, refine.
#pragma once

#include "core/registry.h"
#include "timealloc/time_allocator.h"

namespace trajlab {

// Factories build each type with its default Options (factor 1).
Registry<TimeAllocator>& TimeAllocatorRegistry();

}  // namespace trajlab
