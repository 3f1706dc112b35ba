#include "captions/fact_rules.h"

#include <algorithm>
#include <cmath>

#include "captions/caption_thresholds.h"

namespace ig::captions {

double distance(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

Fact gripper_fact(const FrameState& s, int64_t t) {
  const double width = s.value("qpos", t, 7) + s.value("qpos", t, 8);
  return {"gripper", "", "", width >= kOpenWidth ? "open" : "closed", width};
}

Fact relation_fact(const std::string& object, bool grasped, const std::array<double, 3>& tcp, const Extent& e) {
  // The extent's point nearest the TCP.
  double along = 0;
  for (int k = 0; k < 3; ++k) along += (tcp[k] - e.centre[k]) * e.axis[k];
  along = std::clamp(along, -e.half_length, e.half_length);
  std::array<double, 3> p{};
  for (int k = 0; k < 3; ++k) p[k] = e.centre[k] + along * e.axis[k];
  const double d = distance(tcp, p);
  const double xy = std::hypot(tcp[0] - p[0], tcp[1] - p[1]);
  const double over_top = tcp[2] - p[2] - e.half_height;
  std::string v = "away";
  if (grasped) v = "holding";
  else if (d <= kAroundDist) v = "around";
  else if (xy <= kAboveXy && over_top >= kAboveClearance) v = "above";
  else if (d <= kNearDist) v = "near";
  return {"relation", object, "", v, d};
}

Fact height_fact(const std::string& object, double h) {
  const char* v = h < kOnTable ? "on_table" : h < kLow ? "low" : h < kHigh ? "lifted" : "high";
  return {"height", object, "", v, h};
}

}  // namespace ig::captions
