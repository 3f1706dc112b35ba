#include "sim/robot/panda_mjcf.h"

#include <sstream>

namespace ig::sim::panda {

std::string joint_name(int i) {
  if (i < kArmDof) return "panda_joint" + std::to_string(i + 1);
  return "panda_finger_joint" + std::to_string(i - kArmDof + 1);
}

namespace {

// Collision capsules of radius ~0.05-0.06 m per link (method.md §7), all
// in the robot's collision class: they touch the world and objects but not
// each other (adjacent links overlap by construction).
std::string joint_xml(int i) {
  std::ostringstream s;
  s << "<joint name=\"" << joint_name(i) << "\" class=\"panda_arm\" range=\"" << kLower[i] << " " << kUpper[i]
    << "\"/>";
  return s.str();
}

}  // namespace

std::string body_xml() {
  std::ostringstream s;
  // Inertial values: mass, centre of mass and principal inertias of the real
  // Panda links (franka_description / MuJoCo Menagerie).
  s << "<body name=\"panda_link0\" pos=\"" << kBasePos[0] << " " << kBasePos[1] << " " << kBasePos[2] << "\">\n"
    << " <inertial pos=\"-0.041 0 0.05\" mass=\"0.63\" diaginertia=\"0.0032 0.0037 0.0032\"/>\n"
    << " <geom class=\"panda_col\" type=\"cylinder\" size=\"0.07 0.07\" pos=\"0 0 0.07\"/>\n"
    << " <body name=\"panda_link1\" pos=\"0 0 0.333\">\n"
    << "  <inertial pos=\"0.0039 0.0021 -0.0476\" mass=\"4.97\" diaginertia=\"0.7034 0.7066 0.0091\"/>\n"
    << "  " << joint_xml(0) << "\n"
    << "  <geom class=\"panda_col\" type=\"capsule\" fromto=\"0 0 -0.19 0 0 -0.02\" size=\"0.06\"/>\n"
    << "  <body name=\"panda_link2\" quat=\"0.7071068 -0.7071068 0 0\">\n"
    << "   <inertial pos=\"-0.0031 -0.0287 0.0035\" mass=\"0.647\" diaginertia=\"0.0080 0.0281 0.0260\"/>\n"
    << "   " << joint_xml(1) << "\n"
    << "   <geom class=\"panda_col\" type=\"capsule\" fromto=\"0 0 -0.06 0 0 0.06\" size=\"0.06\"/>\n"
    << "   <geom class=\"panda_col\" type=\"capsule\" fromto=\"0 -0.04 0 0 -0.2 0\" size=\"0.06\"/>\n"
    << "   <body name=\"panda_link3\" pos=\"0 -0.316 0\" quat=\"0.7071068 0.7071068 0 0\">\n"
    << "    <inertial pos=\"0.0275 0.0393 -0.0665\" mass=\"3.229\" diaginertia=\"0.0372 0.0362 0.0108\"/>\n"
    << "    " << joint_xml(2) << "\n"
    << "    <geom class=\"panda_col\" type=\"capsule\" fromto=\"0 0 -0.14 0 0 -0.02\" size=\"0.06\"/>\n"
    << "    <geom class=\"panda_col\" type=\"capsule\" fromto=\"0.0825 0 -0.06 0.0825 0 0.04\" size=\"0.055\"/>\n"
    << "    <body name=\"panda_link4\" pos=\"0.0825 0 0\" quat=\"0.7071068 0.7071068 0 0\">\n"
    << "     <inertial pos=\"-0.0532 0.1044 0.0275\" mass=\"3.588\" diaginertia=\"0.0259 0.0196 0.0283\"/>\n"
    << "     " << joint_xml(3) << "\n"
    << "     <geom class=\"panda_col\" type=\"capsule\" fromto=\"-0.0825 0.1 0 -0.0825 0.06 0\" size=\"0.055\"/>\n"
    << "     <geom class=\"panda_col\" type=\"capsule\" fromto=\"0 0 0 -0.0825 0.06 0\" size=\"0.055\"/>\n"
    << "     <body name=\"panda_link5\" pos=\"-0.0825 0.384 0\" quat=\"0.7071068 -0.7071068 0 0\">\n"
    << "      <inertial pos=\"-0.0120 0.0411 -0.0384\" mass=\"1.226\" diaginertia=\"0.0355 0.0295 0.0086\"/>\n"
    << "      " << joint_xml(4) << "\n"
    << "      <geom class=\"panda_col\" type=\"capsule\" fromto=\"0 0 -0.26 0 0 -0.12\" size=\"0.05\"/>\n"
    << "      <geom class=\"panda_col\" type=\"capsule\" fromto=\"0 0.07 -0.12 0 0.07 -0.02\" size=\"0.04\"/>\n"
    << "      <body name=\"panda_link6\" quat=\"0.7071068 0.7071068 0 0\">\n"
    << "       <inertial pos=\"0.0601 -0.0141 -0.0105\" mass=\"1.667\" diaginertia=\"0.0020 0.0044 0.0054\"/>\n"
    << "       " << joint_xml(5) << "\n"
    << "       <geom class=\"panda_col\" type=\"capsule\" fromto=\"0 0 -0.03 0.088 0 0\" size=\"0.045\"/>\n"
    << "       <body name=\"panda_link7\" pos=\"0.088 0 0\" quat=\"0.7071068 0.7071068 0 0\">\n"
    << "        <inertial pos=\"0.0105 -0.0043 0.0616\" mass=\"0.736\" diaginertia=\"0.0125 0.0100 0.0048\"/>\n"
    << "        " << joint_xml(6) << "\n"
    << "        <geom class=\"panda_col\" type=\"capsule\" fromto=\"0 0 -0.03 0 0 0.07\" size=\"0.04\"/>\n"
    << "        <body name=\"panda_link8\" pos=\"0 0 0.107\">\n"
    // The hand, rotated -45 deg about z relative to the flange.
    << "         <body name=\"" << kHandBody << "\" quat=\"0.92387953251128674 0 0 -0.38268343236508978\">\n"
    << "          <inertial pos=\"-0.01 0 0.03\" mass=\"0.73\" diaginertia=\"0.0010 0.0025 0.0017\"/>\n"
    << "          <geom class=\"panda_col\" type=\"box\" size=\"0.025 0.1 0.028\" pos=\"0 0 0.03\"/>\n"
    << "          <site name=\"" << kTcpSite << "\" pos=\"0 0 " << kTcpOffset << "\" size=\"0.005\" group=\"4\"/>\n"
    // Two fingers sliding along +-y of the hand (the right one is turned
    // 180 deg about z, so both open along their own +y). The pads are the
    // high-friction inner faces that hold objects; their centre is the TCP.
    << "          <body name=\"" << kLeftFinger << "\" pos=\"0 0 0.0584\">\n"
    << "           <inertial pos=\"0 0.01 0.03\" mass=\"0.015\" diaginertia=\"2.4e-6 2.4e-6 7.5e-7\"/>\n"
    << "           <joint name=\"" << joint_name(7) << "\" class=\"panda_finger\"/>\n"
    << "           <geom class=\"panda_col\" type=\"box\" size=\"0.01 0.008 0.016\" pos=\"0 0.016 0.016\"/>\n"
    << "           <geom name=\"left_pad\" class=\"panda_pad\" pos=\"0 0.005 0.045\"/>\n"
    << "          </body>\n"
    << "          <body name=\"" << kRightFinger << "\" pos=\"0 0 0.0584\" quat=\"0 0 0 1\">\n"
    << "           <inertial pos=\"0 0.01 0.03\" mass=\"0.015\" diaginertia=\"2.4e-6 2.4e-6 7.5e-7\"/>\n"
    << "           <joint name=\"" << joint_name(8) << "\" class=\"panda_finger\"/>\n"
    << "           <geom class=\"panda_col\" type=\"box\" size=\"0.01 0.008 0.016\" pos=\"0 0.016 0.016\"/>\n"
    << "           <geom name=\"right_pad\" class=\"panda_pad\" pos=\"0 0.005 0.045\"/>\n"
    << "          </body>\n"
    << "         </body>\n"
    << "        </body>\n"
    << "       </body>\n"
    << "      </body>\n"
    << "     </body>\n"
    << "    </body>\n"
    << "   </body>\n"
    << "  </body>\n"
    << " </body>\n"
    << "</body>\n";
  return s.str();
}

// Defaults classes used above; they go in the scene's <default>.
std::string actuator_xml() {
  std::ostringstream s;
  // Position servos as `general` actuators: force = kp*ctrl - kp*q - kd*qd,
  // clamped to the joint's torque limit.
  for (int i = 0; i < kArmDof; ++i)
    s << "<general name=\"act_" << joint_name(i) << "\" joint=\"" << joint_name(i) << "\" gainprm=\"" << kArmKp[i]
      << "\" biastype=\"affine\" biasprm=\"0 " << -kArmKp[i] << " " << -kArmKd[i] << "\" forcelimited=\"true\" forcerange=\""
      << -kTorque[i] << " " << kTorque[i] << "\" ctrllimited=\"false\"/>\n";
  for (int i = kArmDof; i < kDof; ++i)
    s << "<general name=\"act_" << joint_name(i) << "\" joint=\"" << joint_name(i) << "\" gainprm=\"" << kFingerKp
      << "\" biastype=\"affine\" biasprm=\"0 " << -kFingerKp << " " << -kFingerKd
      << "\" forcelimited=\"true\" forcerange=\"" << -kFingerForce << " " << kFingerForce
      << "\" ctrllimited=\"false\"/>\n";
  return s.str();
}

}  // namespace ig::sim::panda
