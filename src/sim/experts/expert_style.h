#pragma once
// The knobs that make scripted experts' demonstrations differ (the
// paper's multi-expert data): approach height, speed profile, pauses,
// grasp yaw among the cube's four symmetries, via-points and seeded
// action noise. Shared by every task's expert.
#include <string>
#include <vector>

namespace ig::sim {

struct ExpertStyle {
  std::string name;
  double approach_height;  // m above the object's centre before descending
  double lift_height;      // m the object is raised right after the grasp
  double speed;            // max TCP travel per control step (m)
  double gain;             // fraction of the remaining distance per step (ease-in)
  int yaw_rank;            // 0: the grasp yaw nearest the hand's, 1: the next one
  int pause_steps;         // still steps after closing and before releasing
  double via_height;       // > 0: carry through a via-point this high (m, world z)
  double noise;            // std of N(0, .) added to the arm actions
};

// Known styles: direct, high_arc, cautious (docs/sim.md).
const std::vector<ExpertStyle>& expert_style_table();
// Throws ig::Error naming the known styles.
const ExpertStyle& find_expert_style(const std::string& name);

}  // namespace ig::sim
