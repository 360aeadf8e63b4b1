#include "timealloc/time_allocator_registry.h"

#include <memory>

#include "timealloc/cosine_allocator.h"
#include "timealloc/equal_allocator.h"
#include "timealloc/nfabian_allocator.h"
#include "timealloc/ramp_per_segment_allocator.h"
#include "timealloc/refine_allocator.h"
#include "timealloc/trapezoidal_allocator.h"
#include "timealloc/uniform_allocator.h"

namespace trajlab {
namespace {

template <typename Type>
std::unique_ptr<TimeAllocator> Make(ConfigReader&) {
  return std::make_unique<Type>();
}

}  // namespace

Registry<TimeAllocator>& TimeAllocatorRegistry() {
  static Registry<TimeAllocator> registry(
      "time allocation", {
                             {"uniform", "constant speed, time proportional to length (Fig. 3a)", &Make<UniformAllocator>},
                             {"equal", "the same duration for every segment", &Make<EqualAllocator>},
                             {"trapezoidal", "trapezoidal velocity profile along the path (Fig. 3b)", &Make<TrapezoidalAllocator>},
                             {"cosine", "1 - cos acceleration ramp (eq. 11)", &Make<CosineAllocator>},
                             {"ramp_per_segment", "rest-to-rest ramp on every segment", &Make<RampPerSegmentAllocator>},
                             {"nfabian", "length/speed heuristic with extra time at the ends", &Make<NfabianAllocator>},
                             {"refine", "durations refined by NLopt on the trajectory cost",
                              [](ConfigReader& r) -> std::unique_ptr<TimeAllocator> {
                                return std::make_unique<RefineAllocator>(
                                    ReadRefineAllocatorOptions(r));
                              }},
                         });
  return registry;
}

}  // namespace trajlab
