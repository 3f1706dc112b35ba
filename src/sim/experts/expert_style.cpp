#include "sim/experts/expert_style.h"

#include "core/error.h"

namespace ig::sim {

const std::vector<ExpertStyle>& expert_style_table() {
  static const std::vector<ExpertStyle> table = {
      // Straight lines at full speed, nearest grasp yaw, no pauses.
      {"direct", 0.05, 0.04, 0.015, 0.5, 0, 0, 0.0, 0.02},
      // High approach, a high via-point while carrying, the other grasp yaw.
      {"high_arc", 0.12, 0.10, 0.02, 0.5, 1, 0, 0.35, 0.03},
      // Slow with ease-in, pauses around grasp and release, more noise.
      {"cautious", 0.08, 0.06, 0.009, 0.3, 0, 3, 0.0, 0.05},
  };
  return table;
}

const ExpertStyle& find_expert_style(const std::string& name) {
  std::string known;
  for (const auto& s : expert_style_table()) {
    if (s.name == name) return s;
    known += (known.empty() ? "" : ", ") + s.name;
  }
  fail("style", "unknown expert style '" + name + "' (known: " + known + ")");
}

}  // namespace ig::sim
