#include "sim/experts/turn_faucet_expert.h"

#include <algorithm>
#include <cmath>

#include "sim/robot/diff_ik.h"

namespace ig::sim {

namespace {
enum Phase { kStart, kNear, kAligned, kContacted, kReadyToTurn };
constexpr double kFingerHalf = 0.012;  // half-size of the closed finger pair around the TCP
constexpr double kStartedTurning = 0.05;
constexpr double kPress = 0.008;     // m the push aim sits inside the standoff
constexpr double kOvershoot = 0.25;  // rad past the target the aim may go

using V3 = std::array<double, 3>;
V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
V3 add_scaled(const V3& a, const V3& b, double s) { return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 cross(const V3& a, const V3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
V3 unit(const V3& v) {
  const double n = std::sqrt(dot(v, v));
  return {v[0] / n, v[1] / n, v[2] / n};
}
// v turned by angle about the unit axis a (Rodrigues).
V3 rotate(const V3& v, const V3& a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  const V3 axv = cross(a, v);
  const double ad = dot(a, v) * (1 - c);
  return {v[0] * c + axv[0] * s + a[0] * ad, v[1] * c + axv[1] * s + a[1] * ad, v[2] * c + axv[2] * s + a[2] * ad};
}
}  // namespace

std::vector<std::string> TurnFaucetExpert::names() {
  return {"start", "near", "aligned", "contacted", "ready_to_turn"};
}

TurnFaucetExpert::TurnFaucetExpert(TurnFaucet& env, const ExpertStyle& style, uint64_t seed)
    : ExpertPolicy(env, style, seed), task_(env) {
  start_angle_ = task_.current_angle();
  standoff_ = task_.faucet().push_half_width() + kFingerHalf + 0.004;
  // One hand yaw for the whole push (the closed finger pair is nearly
  // square, so it pushes with any face): the tangent's heading, or its
  // opposite, whichever the hand reaches with less turning.
  const V3 a = task_.joint_axis(), c = task_.joint_anchor(), g = task_.grip_pos();
  const V3 r = sub(g, c);
  const V3 t = unit(cross(a, add_scaled(r, a, -dot(r, a))));
  const double now = hand_yaw(env_.data(), env_.robot());
  yaw_ = now;
  if (std::hypot(t[0], t[1]) > 0.3) {
    const double y0 = std::atan2(t[1], t[0]);
    const double y1 = wrap_angle(y0 + M_PI);
    yaw_ = std::fabs(wrap_angle(y0 - now)) < std::fabs(wrap_angle(y1 - now)) ? y0 : y1;
    // The other face, if the style asks for the second choice.
    if (style.yaw_rank == 1) yaw_ = yaw_ == y0 ? y1 : y0;
    if (std::fabs(wrap_angle(yaw_ - now)) > 2.0) yaw_ = yaw_ == y0 ? y1 : y0;
  }
}

V3 TurnFaucetExpert::push_point(double ahead, double press) const {
  const V3 a = task_.joint_axis(), c = task_.joint_anchor();
  const V3 r = rotate(sub(task_.grip_pos(), c), a, ahead);
  const V3 radial = add_scaled(r, a, -dot(r, a));
  const V3 t = unit(cross(a, radial));
  return add_scaled(add_scaled(c, r, 1.0), t, -(standoff_ - press));
}

V3 TurnFaucetExpert::approach_point() const {
  // Out along the axis on the handle's free side (the handle is built along
  // +axis from its pivot), clear of the handle's thickness.
  return add_scaled(push_point(0), task_.joint_axis(), std::max(0.05, style_.approach_height));
}

bool TurnFaucetExpert::phase_done(int phase) {
  const V3 t = tcp();
  switch (phase) {
    case kStart:
      return via_ >= 2 && dist(t, approach_point()) < 0.01 && std::fabs(yaw_error(yaw_)) < 0.08;
    case kNear:
      return dist(t, push_point(0)) < 0.005;
    case kAligned:
      return task_.finger_touches_handle();
    case kContacted:
      return task_.current_angle() >= start_angle_ + kStartedTurning;
    default:
      return false;
  }
}

void TurnFaucetExpert::phase_action(int phase, float action[8]) {
  const V3 a = task_.joint_axis(), c = task_.joint_anchor(), g = task_.grip_pos();
  const V3 r = sub(g, c);
  const double radius = std::max(0.03, std::sqrt(std::max(0.0, dot(r, r) - dot(r, a) * dot(r, a))));
  switch (phase) {
    case kStart: {
      // Up to a height clear of the whole faucet, across, then to the
      // approach point, so the hand never sweeps through the handle.
      const V3 p = approach_point(), t = tcp();
      const double clear = std::max(p[2], task_.joint_anchor()[2] + task_.faucet().arm_length + 0.06);
      const V3 up{t[0], t[1], clear}, across{p[0], p[1], clear};
      if (via_ == 0 && (t[2] >= clear - 0.01 || dist(t, up) < 0.01)) via_ = 1;
      if (via_ == 1 && dist(t, across) < 0.015) via_ = 2;
      move_tcp(via_ == 0 ? up : via_ == 1 ? across : p, yaw_, -1.0, via_ < 2, action);
      break;
    }
    case kNear:
      move_tcp(push_point(0), yaw_, -1.0, false, action, 0.5);
      break;
    default: {
      // Push: aim at the push point a little further round (and pressed
      // in by kPress), so the fingers drive the handle; the aim never goes
      // further than kOvershoot past the target angle.
      const double togo = task_.target_angle() - task_.current_angle();
      const double step = std::min(style_.speed, 0.012) / radius;
      const double ahead = std::clamp(std::min(step, togo + kOvershoot), 0.02, 0.25);
      move_tcp(push_point(ahead, kPress), yaw_, -1.0, false, action, 1.0);
      break;
    }
  }
}

}  // namespace ig::sim
