#include "sim/world/scene_mjcf.h"

#include <cmath>
#include <sstream>

#include "sim/robot/panda_mjcf.h"

namespace ig::sim {

CameraSpec base_camera() { return {"base_camera", {0.3, 0.0, 0.6}, {-0.1, 0.0, 0.1}, 90.0}; }
CameraSpec side_camera() { return {"side_camera", {1.0, 1.0, 0.8}, {0.0, 0.0, 0.35}, 57.3}; }

CameraSpec workspace_camera(const std::string& task) {
  if (task == "PegInsertionSide")  // peg y in [-0.3, 0], box y in [0.2, 0.4]: a wider view from the front
    return {"workspace_camera", {0.55, 0.05, 0.45}, {0.0, 0.05, 0.04}, 68.0};
  if (task == "TurnFaucet")  // faucet at (0.1 +- 0.05, +- 0.05), handles up to ~0.3 m high
    return {"workspace_camera", {0.42, -0.28, 0.40}, {0.08, 0.0, 0.12}, 48.0};
  if (task == "PickCube")  // cube in +-0.1 m, the goal (and the lifted cube) up to ~0.5 m above the table
    return {"workspace_camera", {0.42, 0.28, 0.42}, {-0.02, 0.0, 0.16}, 52.0};
  // StackCube (and others): cubes in +-0.1 m, stacked a few cm up
  return {"workspace_camera", {0.30, 0.22, 0.36}, {-0.02, 0.0, 0.09}, 48.0};
}

std::string camera_xml(const CameraSpec& c) {
  // MuJoCo cameras look along their -z axis with +y up: x = forward x up.
  double f[3] = {c.target[0] - c.eye[0], c.target[1] - c.eye[1], c.target[2] - c.eye[2]};
  double n = std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
  for (double& v : f) v /= n;
  double x[3] = {f[1], -f[0], 0.0};  // f x (0,0,1)
  double xn = std::sqrt(x[0] * x[0] + x[1] * x[1]);
  for (double& v : x) v /= xn;
  double y[3] = {x[1] * f[2] - x[2] * f[1], x[2] * f[0] - x[0] * f[2], x[0] * f[1] - x[1] * f[0]};
  std::ostringstream s;
  s << "<camera name=\"" << c.name << "\" pos=\"" << c.eye[0] << " " << c.eye[1] << " " << c.eye[2] << "\" xyaxes=\""
    << x[0] << " " << x[1] << " " << x[2] << " " << y[0] << " " << y[1] << " " << y[2] << "\" fovy=\"" << c.fovy_deg
    << "\"/>";
  return s.str();
}

std::string scene_xml(const std::string& model_name, const std::string& task_bodies) {
  std::ostringstream s;
  // 500 Hz physics. The implicit integrator keeps the stiff PD servos
  // stable; elliptic friction cones with a high impratio keep grasped
  // objects from creeping out of the pads.
  // No multisampling offscreen: it doubles the software-rendering cost of
  // a 128x128 frame for little visible gain.
  s << "<mujoco model=\"" << model_name << "\">\n"
    << "<compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << "<option timestep=\"0.002\" integrator=\"implicit\" cone=\"elliptic\" impratio=\"10\"/>\n"
    << "<size nconmax=\"200\" njmax=\"600\"/>\n"
    << "<visual><global offwidth=\"128\" offheight=\"128\"/><quality offsamples=\"0\"/>"
    << "<headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.5 0.5 0.5\"/></visual>\n"
    << "<asset>\n"
    << " <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.55 0.5 0.45\" rgb2=\"0.45 0.4 0.35\" "
       "width=\"256\" height=\"256\"/>\n"
    << " <material name=\"table\" texture=\"grid\" texrepeat=\"8 8\" reflectance=\"0\"/>\n"
    << " <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"0.8 0.85 0.9\" rgb2=\"0.3 0.35 0.4\" "
       "width=\"64\" height=\"64\"/>\n"
    << "</asset>\n"
    << "<default>\n"
    // Arm joints: reflected rotor inertia (armature) as on the real arm.
    << " <default class=\"panda_arm\"><joint type=\"hinge\" axis=\"0 0 1\" armature=\"0.05\" damping=\"0\"/></default>\n"
    << " <default class=\"panda_finger\"><joint type=\"slide\" axis=\"0 1 0\" range=\"0 " << panda::kFingerMax
    << "\" armature=\"0.1\" damping=\"0\"/></default>\n"
    // Robot geoms collide with the world and objects (contype 1) but not
    // with each other (conaffinity 0).
    << " <default class=\"panda_col\"><geom contype=\"1\" conaffinity=\"0\" rgba=\"0.92 0.92 0.95 1\" "
       "friction=\"1 0.005 0.0001\"/></default>\n"
    << " <default class=\"panda_pad\"><geom type=\"box\" size=\"0.01 0.005 0.012\" contype=\"1\" conaffinity=\"0\" "
       "condim=\"4\" friction=\"2 0.02 0.0001\" solref=\"0.004 1\" solimp=\"0.99 0.999 0.001\" "
       "rgba=\"0.2 0.2 0.2 1\"/></default>\n"
    << " <default class=\"object\"><geom contype=\"1\" conaffinity=\"1\" condim=\"4\" density=\"1000\" "
       "friction=\"1 0.02 0.0001\" solref=\"0.004 1\" solimp=\"0.99 0.999 0.001\"/></default>\n"
    << " <default class=\"marker\"><geom contype=\"0\" conaffinity=\"0\" group=\"0\"/></default>\n"
    << "</default>\n"
    << "<worldbody>\n"
    << " <light pos=\"0 0 2\" dir=\"0 0 -1\" diffuse=\"0.6 0.6 0.6\" directional=\"true\" castshadow=\"false\"/>\n"
    << " <geom name=\"table\" type=\"plane\" size=\"2 2 0.1\" material=\"table\" contype=\"1\" conaffinity=\"1\"/>\n"
    << " " << camera_xml(base_camera()) << "\n"
    << " " << camera_xml(side_camera()) << "\n"
    << " " << camera_xml(workspace_camera(model_name)) << "\n"
    << panda::body_xml() << task_bodies << "</worldbody>\n"
    << "<actuator>\n"
    << panda::actuator_xml() << "</actuator>\n"
    << "</mujoco>\n";
  return s.str();
}

}  // namespace ig::sim
