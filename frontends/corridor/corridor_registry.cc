#include "frontends/corridor/corridor_registry.h"

#include <memory>

#include "frontends/corridor/box_inflation.h"

namespace trajlab {

Registry<CorridorGenerator>& CorridorGeneratorRegistry() {
  static Registry<CorridorGenerator> registry(
      "corridor generator",
      {
          {"box_inflation", "boxes grown around the path until they touch obstacles (paper Fig. 2)", [](ConfigReader& r) {
             return std::make_unique<BoxInflationCorridor>(ReadBoxInflationOptions(r));
           }},
      });
  return registry;
}

}  // namespace trajlab
