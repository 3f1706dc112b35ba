#pragma once
// The facts every task shares, as rules on plain geometry: the gripper's
// opening, where the gripper is relative to an object, and how high an
// object is above the table. Thresholds in captions/caption_thresholds.h.
#include <array>
#include <string>

#include "captions/caption_fact.h"
#include "captions/frame_state.h"

namespace ig::captions {

// "gripper": open | closed, from the two finger joints (qpos columns 7, 8
// of the Panda's 9); measure = their sum, the opening in metres.
Fact gripper_fact(const FrameState& s, int64_t t);

// An object's extent for the gripper relation: a point (cubes) or a
// segment of half-length `half_length` along `axis` (the peg), and the
// half-height of its top above that point or segment.
struct Extent {
  std::array<double, 3> centre{};
  std::array<double, 3> axis{1, 0, 0};  // unit
  double half_length = 0;
  double half_height = 0;
};

// "relation(object)": holding (the task's grasp flag) | around | above |
// near | away, first that applies, in that order; measure = the TCP's
// distance to the extent's nearest point.
Fact relation_fact(const std::string& object, bool grasped, const std::array<double, 3>& tcp, const Extent& e);

// "height(object)": on_table | low | lifted | high; measure = the height of
// the object's lowest point above the table.
Fact height_fact(const std::string& object, double bottom_above_table);

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b);

}  // namespace ig::captions
