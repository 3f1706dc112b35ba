#include "sim/tasks/faucet_models.h"

#include <cmath>
#include <sstream>

#include "core/error.h"

namespace ig::sim {

namespace {

using V3 = std::array<double, 3>;
constexpr double kPi = 3.14159265358979323846;

V3 cross(const V3& a, const V3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
V3 normalized(V3 v) {
  const double n = std::sqrt(dot(v, v));
  return {v[0] / n, v[1] / n, v[2] / n};
}
V3 tilted(double angle_deg, double toward_x, double toward_y) {
  const double t = angle_deg * kPi / 180;
  return normalized({std::sin(t) * toward_x, std::sin(t) * toward_y, std::cos(t)});
}

// The handle frame's reference direction (its local +x before the start
// azimuth): "up" projected off the axis, or for near-vertical axes the
// direction towards the robot (-x).
V3 handle_reference_dir(const V3& axis) {
  V3 ref = std::fabs(axis[2]) > 0.9 ? V3{-1, 0, 0} : V3{0, 0, 1};
  const double d = dot(ref, axis);
  return normalized({ref[0] - d * axis[0], ref[1] - d * axis[1], ref[2] - d * axis[2]});
}

// Quaternion (w x y z) of the rotation whose columns are x, y, z.
std::array<double, 4> quat_from_axes(const V3& x, const V3& y, const V3& z) {
  const double m00 = x[0], m11 = y[1], m22 = z[2], tr = m00 + m11 + m22;
  std::array<double, 4> q;
  if (tr > 0) {
    const double s = std::sqrt(tr + 1.0) * 2;
    q = {0.25 * s, (y[2] - z[1]) / s, (z[0] - x[2]) / s, (x[1] - y[0]) / s};
  } else if (m00 > m11 && m00 > m22) {
    const double s = std::sqrt(1.0 + m00 - m11 - m22) * 2;
    q = {(y[2] - z[1]) / s, 0.25 * s, (y[0] + x[1]) / s, (z[0] + x[2]) / s};
  } else if (m11 > m22) {
    const double s = std::sqrt(1.0 + m11 - m00 - m22) * 2;
    q = {(z[0] - x[2]) / s, (y[0] + x[1]) / s, 0.25 * s, (z[1] + y[2]) / s};
  } else {
    const double s = std::sqrt(1.0 + m22 - m00 - m11) * 2;
    q = {(x[1] - y[0]) / s, (z[0] + x[2]) / s, (z[1] + y[2]) / s, 0.25 * s};
  }
  return q;
}

FaucetModel base_model(std::string id, std::string family, bool zero_shot) {
  FaucetModel m;
  m.id = std::move(id);
  m.family = std::move(family);
  m.zero_shot = zero_shot;
  return m;
}

// A handle on top of the base turning about a (possibly tilted) vertical axis.
void on_top(FaucetModel& m, double base_height, V3 axis) {
  m.base_height = base_height;
  m.pivot = {0, 0, base_height};
  m.axis = axis;
}
// A handle on the robot-facing side of the base, turning about a horizontal
// axis pointing at the robot (-x), or sideways (-y) for side == true.
void on_side(FaucetModel& m, double base_height, double pivot_height, bool sideways) {
  m.base_height = base_height;
  m.pivot = sideways ? V3{0, -(m.base_radius + 0.004), pivot_height} : V3{-(m.base_radius + 0.004), 0, pivot_height};
  m.axis = sideways ? V3{0, -1, 0} : V3{-1, 0, 0};
}

std::vector<FaucetModel> build_models() {
  std::vector<FaucetModel> v;
  FaucetModel m;
  // ---- training models (10) ----
  m = base_model("lever_short", "lever", false);
  on_top(m, 0.10, {0, 0, 1});
  m.arm_length = 0.08, m.q_min = 0, m.q_max = 1.57, m.start_azimuth = 1.2;
  v.push_back(m);

  m = base_model("lever_long", "lever", false);
  on_top(m, 0.12, {0, 0, 1});
  m.arm_length = 0.13, m.arm_half_width = 0.007, m.q_min = -0.3, m.q_max = 1.3, m.start_azimuth = 0.9;
  v.push_back(m);

  m = base_model("lever_tilted", "lever", false);
  on_top(m, 0.11, tilted(20, -1, 0));
  m.arm_length = 0.10, m.q_min = 0, m.q_max = 1.8, m.start_azimuth = 1.0;
  v.push_back(m);

  m = base_model("lever_side", "lever", false);
  on_side(m, 0.17, 0.12, false);
  // Starts 0.8 rad past the top and is pushed on down over the side.
  m.arm_length = 0.09, m.q_min = -0.8, m.q_max = 0.8, m.start_azimuth = 0.8;
  v.push_back(m);

  m = base_model("knob_fin", "knob", false);
  on_top(m, 0.10, {0, 0, 1});
  m.hub_radius = 0.03, m.hub_half_height = 0.02, m.arm_length = 0.065, m.arm_half_width = 0.006;
  m.arm_half_thickness = 0.016, m.grip_fraction = 0.85, m.q_min = 0, m.q_max = 2.4, m.start_azimuth = 1.4;
  v.push_back(m);

  m = base_model("knob_fin_low", "knob", false);
  on_top(m, 0.06, {0, 0, 1});
  m.base_radius = 0.04, m.hub_radius = 0.035, m.hub_half_height = 0.018, m.arm_length = 0.075;
  m.arm_half_width = 0.007, m.arm_half_thickness = 0.014, m.grip_fraction = 0.85;
  m.q_min = -1.0, m.q_max = 1.2, m.start_azimuth = 1.6;
  v.push_back(m);

  m = base_model("cross4", "cross", false);
  on_top(m, 0.11, {0, 0, 1});
  m.arms = 4, m.arm_length = 0.07, m.arm_half_width = 0.006, m.q_min = 0, m.q_max = 1.4, m.start_azimuth = 0.6;
  v.push_back(m);

  m = base_model("cross3_tilted", "cross", false);
  on_top(m, 0.12, tilted(15, 0, 1));
  m.arms = 3, m.arm_length = 0.08, m.q_min = 0, m.q_max = 1.5, m.start_azimuth = 1.1;
  v.push_back(m);

  m = base_model("wheel_small", "wheel", false);
  on_top(m, 0.10, {0, 0, 1});
  m.arms = 3, m.arm_length = 0.06, m.arm_half_width = 0.006, m.grip_fraction = 1.0;
  m.q_min = 0, m.q_max = 2.0, m.start_azimuth = 1.3;
  v.push_back(m);

  m = base_model("wheel_side", "wheel", false);
  on_side(m, 0.19, 0.13, false);
  m.arms = 4, m.arm_length = 0.07, m.arm_half_width = 0.006, m.grip_fraction = 1.0;
  m.q_min = 0, m.q_max = 1.6, m.start_azimuth = -0.8;
  v.push_back(m);

  // ---- zero-shot models (4): new families or clearly new proportions ----
  m = base_model("zs_star5", "star", true);
  on_top(m, 0.12, tilted(25, 0, 1));
  m.arms = 5, m.arm_length = 0.10, m.arm_half_width = 0.005, m.arm_half_thickness = 0.006;
  m.q_min = 0, m.q_max = 1.2, m.start_azimuth = 0.8;
  v.push_back(m);

  m = base_model("zs_tbar", "tbar", true);
  on_top(m, 0.13, {0, 0, 1});
  m.arm_length = 0.11, m.grip_fraction = 0.6, m.q_min = -0.5, m.q_max = 1.2, m.start_azimuth = 1.0;
  v.push_back(m);

  m = base_model("zs_paddle", "paddle", true);
  on_top(m, 0.09, tilted(35, -1, 0));
  m.hub_radius = 0.02, m.arm_length = 0.07, m.arm_half_width = 0.03, m.arm_half_thickness = 0.005;
  m.grip_fraction = 0.75, m.q_min = 0, m.q_max = 1.7, m.start_azimuth = 1.2;
  v.push_back(m);

  // A wheel 1.7x the largest training one, lying low (its top stays under
  // the hand's start pose, TCP about 0.16 m above the table).
  m = base_model("zs_bigwheel", "wheel", true);
  on_top(m, 0.05, {0, 0, 1});
  m.arms = 6, m.arm_length = 0.12, m.arm_half_width = 0.007, m.arm_half_thickness = 0.007;
  m.hub_half_height = 0.012, m.q_min = 0, m.q_max = 1.3, m.start_azimuth = 1.0;
  v.push_back(m);
  return v;
}

std::string fmt(const V3& v) {
  std::ostringstream s;
  s.precision(9);
  s << v[0] << " " << v[1] << " " << v[2];
  return s.str();
}

}  // namespace

std::array<double, 3> FaucetModel::grip_local() const {
  // Arms and rims sit at mid-hub height along the axis; a wheel's grip is
  // 60% up its pin.
  if (family == "wheel") return {arm_length, 0, hub_half_height + arm_half_thickness + 0.6 * kPinLength};
  return {grip_fraction * arm_length, 0, hub_half_height};
}

double FaucetModel::push_half_width() const { return family == "wheel" ? kPinRadius : arm_half_width; }

const std::vector<FaucetModel>& faucet_models() {
  static const std::vector<FaucetModel> models = build_models();
  return models;
}

std::vector<std::string> faucet_model_ids(bool zero_shot) {
  std::vector<std::string> ids;
  for (const auto& m : faucet_models())
    if (m.zero_shot == zero_shot) ids.push_back(m.id);
  return ids;
}

const FaucetModel& faucet_model(const std::string& id, const std::string& source) {
  std::string known;
  for (const auto& m : faucet_models()) {
    if (m.id == id) return m;
    known += (known.empty() ? "" : ", ") + m.id;
  }
  fail(source, "model_id", "unknown faucet '" + id + "' (known: " + known + ")");
}

const std::string& faucet_model_for_seed(uint64_t seed) {
  static const std::vector<std::string> train = faucet_model_ids(false);
  return train[seed % train.size()];
}

std::string faucet_mjcf(const FaucetModel& m, std::array<double, 3> pos, double yaw) {
  std::ostringstream x;
  x.precision(9);
  const char* metal = "0.7 0.72 0.75 1";
  const char* handle_rgba = m.zero_shot ? "0.9 0.5 0.1 1" : "0.2 0.45 0.85 1";
  x << "<body name=\"faucet\" pos=\"" << fmt(pos) << "\" quat=\"" << std::cos(yaw / 2) << " 0 0 "
    << std::sin(yaw / 2) << "\">\n";
  // Base pipe and a spout pointing away from the robot (+x), below any
  // top-mounted handle's sweep.
  x << "  <geom name=\"faucet_base\" type=\"cylinder\" pos=\"0 0 " << m.base_height / 2 << "\" size=\""
    << m.base_radius << " " << m.base_height / 2 << "\" contype=\"0\" conaffinity=\"1\" rgba=\"" << metal << "\"/>\n";
  x << "  <geom name=\"faucet_base_spout\" type=\"box\" pos=\"" << m.base_radius + m.spout_length / 2 << " 0 "
    << 0.7 * m.base_height << "\" size=\"" << m.spout_length / 2 << " 0.012 0.01\" contype=\"0\" conaffinity=\"1\" rgba=\"" << metal << "\"/>\n";

  // Handle frame: z = axis, x = reference direction turned by start_azimuth.
  const V3 a = normalized(m.axis);
  const V3 r = handle_reference_dir(a);
  const V3 rr = cross(a, r);
  const double c = std::cos(m.start_azimuth), s = std::sin(m.start_azimuth);
  const V3 hx{c * r[0] + s * rr[0], c * r[1] + s * rr[1], c * r[2] + s * rr[2]};
  const V3 hy = cross(a, hx);
  const auto q = quat_from_axes(hx, hy, a);
  x << "  <body name=\"faucet_handle\" pos=\"" << fmt(m.pivot) << "\" quat=\"" << q[0] << " " << q[1] << " "
    << q[2] << " " << q[3] << "\">\n";
  // ref = q_min: the handle is built at its start angle, so qpos0 = q_min.
  x << "    <joint name=\"faucet_joint\" type=\"hinge\" axis=\"0 0 1\" limited=\"true\" range=\"" << m.q_min << " "
    << m.q_max << "\" ref=\"" << m.q_min << "\" damping=\"" << m.damping << "\" frictionloss=\"" << m.frictionloss
    << "\" armature=\"0.001\"/>\n";
  const double hh = m.hub_half_height;
  auto geom = [&](const std::string& name, const std::string& type, const V3& p, const V3& size, double angle) {
    x << "    <geom name=\"" << name << "\" type=\"" << type << "\" pos=\"" << fmt(p) << "\" size=\"" << fmt(size)
      << "\" quat=\"" << std::cos(angle / 2) << " 0 0 " << std::sin(angle / 2) << "\" density=\"400\" contype=\"2\" conaffinity=\"1\" friction=\"1 0.005 0.0001\" rgba=\"" << handle_rgba
      << "\"/>\n";
  };
  geom("handle_hub", "cylinder", {0, 0, hh}, {m.hub_radius, hh, 0}, 0);
  // Arms of the hub-and-spoke families: one box per arm from the axis out.
  auto arm = [&](const std::string& name, double angle, double length, double half_width, double half_thick) {
    const V3 p{0.5 * length * std::cos(angle), 0.5 * length * std::sin(angle), hh};
    geom(name, "box", p, {0.5 * length, half_width, half_thick}, angle);
  };
  const int n = std::max(1, m.arms);
  if (m.family == "lever" || m.family == "paddle") {
    arm("handle_arm", 0, m.arm_length, m.arm_half_width, m.arm_half_thickness);
  } else if (m.family == "tbar") {
    arm("handle_arm", 0, m.arm_length, m.arm_half_width, m.arm_half_thickness);
    geom("handle_bar", "box", {m.arm_length, 0, hh}, {m.arm_half_width, 0.04, m.arm_half_thickness}, 0);
  } else if (m.family == "knob") {
    arm("handle_fin", 0, m.arm_length, m.arm_half_width, m.arm_half_thickness);
  } else if (m.family == "cross" || m.family == "star") {
    for (int k = 0; k < n; ++k) {
      const double ang = 2 * kPi * k / n;
      arm("handle_arm" + std::to_string(k), ang, m.arm_length, m.arm_half_width, m.arm_half_thickness);
      geom("handle_tip" + std::to_string(k), "sphere",
           {m.arm_length * std::cos(ang), m.arm_length * std::sin(ang), hh}, {1.3 * m.arm_half_thickness, 0, 0}, 0);
    }
  } else if (m.family == "wheel") {
    for (int k = 0; k < n; ++k)
      arm("handle_spoke" + std::to_string(k), 2 * kPi * k / n, m.arm_length, 0.004, 0.004);
    const int segs = 16;  // the rim: tangent boxes around the circle
    for (int k = 0; k < segs; ++k) {
      const double ang = 2 * kPi * k / segs;
      const V3 p{m.arm_length * std::cos(ang), m.arm_length * std::sin(ang), hh};
      geom("handle_rim" + std::to_string(k), "box", p,
           {m.arm_half_width, m.arm_length * std::tan(kPi / segs) + 0.001, m.arm_half_thickness}, ang);
    }
    geom("handle_pin", "cylinder", {m.arm_length, 0, hh + m.arm_half_thickness + 0.5 * FaucetModel::kPinLength},
         {FaucetModel::kPinRadius, 0.5 * FaucetModel::kPinLength, 0}, 0);
  } else {
    fail("faucet_models", "family", "no geometry for family '" + m.family + "'");
  }
  const auto g = m.grip_local();
  x << "    <site name=\"handle_grip\" pos=\"" << fmt(g) << "\" size=\"0.005\" rgba=\"1 1 0 1\"/>\n";
  x << "  </body>\n</body>\n";
  return x.str();
}

}  // namespace ig::sim
