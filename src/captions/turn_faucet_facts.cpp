// TurnFaucet: the gripper, its relation to the handle, and how far the
// handle has been turned.
#include "captions/caption_thresholds.h"
#include "captions/fact_rules.h"
#include "captions/task_facts.h"

namespace ig::captions {

namespace {

// target_angle_diff (target - start, fixed per episode) and angle_dist
// (target - now) give the angle turned so far; fully = past the target,
// the task's success test (sim/tasks/turn_faucet.cpp). measure = radians turned.
Fact turn_fact(const FrameState& s, int64_t t) {
  const double to_target = s.value("target_angle_diff", t), left = s.value("angle_dist", t);
  const double turned = to_target - left;
  const double share = to_target > 0 ? turned / to_target : 1;
  const char* v = left < 0                 ? "fully"
                  : turned < kTurnStarted  ? "not_turned"
                  : share < 1.0 / 3        ? "slightly"
                  : share < 2.0 / 3        ? "partly"
                                           : "mostly";
  return {"handle_turn", "handle", "", v, turned};
}

std::vector<Fact> facts(const FrameState& s, int64_t t) {
  const auto tcp = s.position("tcp_pose", t), handle = s.position("curr_target_link_pos", t);
  const double d = distance(tcp, handle);
  const char* rel = s.flag("is_contacted", t) ? "touching" : d <= kHandleNearDist ? "near" : "away";
  return {{"scene", "handle", "", "faucet", 0}, gripper_fact(s, t), {"relation", "handle", "", rel, d}, turn_fact(s, t)};
}

}  // namespace

TaskCaptioning turn_faucet_captioning() {
  return {"TurnFaucet",
          {"qpos", "tcp_pose", "curr_target_link_pos", "target_angle_diff", "angle_dist"},
          {"is_contacted"},
          facts};
}

}  // namespace ig::captions
