// The paper's corridor generator (§2.3, Fig. 2), in two stages.
//
// 1. Candidates: walk the dense path; whenever the current cell is outside the last box,
//    seed a new box there and grow it one cell at a time in the four directions in turn,
//    each side stopping at the first occupied cell of the robot-inflated map or at
//    `max_half_size`. The seed is the bounding box of the current cell and the previous one
//    (which lies in the last box), so consecutive candidates share at least a whole cell.
//    For a diagonal step the seed's two side cells are free because the search does not cut
//    corners; a path that does is reported, not silently accepted.
//
// 2. The chain: candidates grown a cell or two apart are nearly equal, and a chain of them
//    has junction centres a cell apart, so time allocation gives 0.1 s segments next to 8 s
//    ones and the Bezier QP (snap cost ∝ T^(−7)) becomes hopelessly ill-conditioned. So:
//    boxes contained in another candidate are dropped, and the corridor is the SHORTEST
//    chain of the remaining boxes from a box holding the start to one holding the goal,
//    consecutive boxes overlapping (a shortest path on the overlap graph: it need not contain
//    every path cell, docs/bezier_corridor.md). A junction narrower than `min_overlap`
//    (in x or in y) is used only where no chain without one exists. Among chains, the
//    order of preference is: fewest narrow junctions, fewest boxes, widest narrowest
//    junction. A box nearly equal to its neighbour is thereby dropped whenever the
//    neighbours cover its stretch of path, which is the merge the near-equality asks for.
//
// Guarantees (the last three also re-checked by CorridorGenerator::Generate): every box is
// free on the inflated map; consecutive boxes overlap with
// positive area (at least one whole cell); the start lies in the first box and the goal in
// the last; no box of the corridor is contained in another candidate.
#pragma once

#include <string>

#include "core/config/config_reader.h"
#include "frontends/corridor/corridor_generator.h"

namespace trajlab {

struct BoxInflationOptions {
  // Largest distance a box side may grow away from its seed, in metres (per side). Bounds the
  // size of the QP's boxes; 2.0 m keeps corridor boxes room-sized in a home map.
  double max_half_size = 2.0;
  // Junctions (box j ∩ box j+1) at least this wide in x and in y, metres, wherever the map
  // allows (rounded up to whole cells, at least one cell). A joint of the trajectory must lie
  // in its junction, and a junction one cell wide pins it there; 0.15 m (3 cells at 0.05 m)
  // leaves the joint room while still fitting the inflated doorways of a home.
  double min_overlap = 0.15;

  bool IsValid(std::string* why) const;
};

// The `corridor[box_inflation]` keys, validated.
BoxInflationOptions ReadBoxInflationOptions(ConfigReader& reader);

class BoxInflationCorridor final : public CorridorGenerator {
 public:
  explicit BoxInflationCorridor(const BoxInflationOptions& options = {});
  std::string name() const override { return "box_inflation"; }
  const BoxInflationOptions& options() const { return options_; }

 protected:
  CorridorResult DoGenerate(const GridMap& map, const std::vector<Cell>& path) const override;

 private:
  BoxInflationOptions options_;
};

}  // namespace trajlab
