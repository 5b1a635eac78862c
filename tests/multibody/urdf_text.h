#pragma once
// URDF text for tests: a robot of links and joints written inline.
#include <sstream>
#include <string>

namespace blocksim {

// A URDF robot from a body of links and joints.
inline std::string Robot(const std::string& body) {
  return "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n<link name=\"world\"/>\n" + body +
         "</robot>\n";
}
inline std::string Link(
    const std::string& name, double mass, const std::string& xyz = "0 0 0",
    const std::string& inertia = "ixx=\"0\" ixy=\"0\" ixz=\"0\" iyy=\"0\" iyz=\"0\" izz=\"0\"",
    const std::string& rpy = "0 0 0") {
  std::ostringstream s;
  s.precision(17);
  s << "<link name=\"" << name << "\"><inertial><origin xyz=\"" << xyz << "\" rpy=\"" << rpy
    << "\"/><mass value=\"" << mass << "\"/><inertia " << inertia << "/></inertial></link>\n";
  return s.str();
}
inline std::string Joint(const std::string& name, const std::string& type,
                         const std::string& parent, const std::string& child,
                         const std::string& axis = "0 0 1", const std::string& xyz = "0 0 0",
                         const std::string& rpy = "0 0 0", const std::string& extra = "") {
  return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent +
         "\"/><child link=\"" + child + "\"/><origin xyz=\"" + xyz + "\" rpy=\"" + rpy +
         "\"/><axis xyz=\"" + axis + "\"/>" + extra + "</joint>\n";
}

}  // namespace blocksim
