#include "multibody/urdf_loader.h"

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

namespace blocksim {

namespace {

// urdfdom reports its errors through console_bridge, a process-wide logger: while one parse
// runs, its messages are collected here instead of printed.
class CollectMessages final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR)
      errors += (errors.empty() ? "" : "; ") + text;
  }
  std::string errors;
};

Mat3 RotationOf(const urdf::Rotation& r) {
  const Eigen::Matrix3d m = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  Mat3 a;
  Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(a.data()) = m;
  return a;
}

Vec3 Of(const urdf::Vector3& v) { return {v.x, v.y, v.z}; }

LinkDescription DescribeLink(const urdf::Link& link) {
  LinkDescription d;
  d.name = link.name;
  if (link.inertial) {
    const urdf::Inertial& in = *link.inertial;
    d.mass_kg = in.mass;
    d.com_m = Of(in.origin.position);
    Eigen::Matrix3d inertia;
    inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    // Given in the <inertial> frame; the description keeps it in the link frame's axes.
    const Mat3 r = RotationOf(in.origin.rotation);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(r.data());
    const Eigen::Matrix3d in_link = rot * inertia * rot.transpose();
    Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(d.inertia_kg_m2.data()) = in_link;
  }
  return d;
}

JointDescription DescribeJoint(const urdf::Joint& joint, const std::string& where,
                               const std::set<std::string>& without_position_limits) {
  JointDescription d;
  d.name = joint.name;
  d.parent = joint.parent_link_name;
  d.child = joint.child_link_name;
  const std::string who = where + ": joint '" + joint.name + "': ";
  switch (joint.type) {
    case urdf::Joint::REVOLUTE:
      d.type = JointType::kRevolute;
      break;
    case urdf::Joint::CONTINUOUS:
      d.type = JointType::kContinuous;
      break;
    case urdf::Joint::PRISMATIC:
      d.type = JointType::kPrismatic;
      break;
    case urdf::Joint::FIXED:
      d.type = JointType::kFixed;
      break;
    case urdf::Joint::FLOATING:
      throw std::invalid_argument(who + "type 'floating' is not supported");
    case urdf::Joint::PLANAR:
      throw std::invalid_argument(who + "type 'planar' is not supported");
    default:
      throw std::invalid_argument(who + "unknown joint type");
  }
  if (joint.mimic) throw std::invalid_argument(who + "mimic joints are not supported");
  const urdf::Pose& origin = joint.parent_to_joint_origin_transform;
  d.origin_xyz_m = Of(origin.position);
  d.origin_rotation = RotationOf(origin.rotation);
  if (d.is_movable()) {
    const Eigen::Vector3d axis(joint.axis.x, joint.axis.y, joint.axis.z);
    const double norm = axis.norm();
    if (!(norm > 0) || !std::isfinite(norm))
      throw std::invalid_argument(who + "axis is zero or not finite");
    const Eigen::Vector3d unit = norm == 1 ? axis : Eigen::Vector3d(axis / norm);
    d.axis = {unit[0], unit[1], unit[2]};
  }
  if (joint.limits) {
    d.limits.has_position_limits =
        (d.type == JointType::kRevolute || d.type == JointType::kPrismatic) &&
        !without_position_limits.count(joint.name);
    d.limits.lower = joint.limits->lower;
    d.limits.upper = joint.limits->upper;
    d.limits.effort = joint.limits->effort;
    d.limits.velocity = joint.limits->velocity;
  }
  return d;
}

// XML is text: UTF-8 without NUL bytes. Checked first, because TinyXML 2.6 steps over a UTF-8
// lead byte's whole sequence without looking, and so reads past the end of a truncated one.
void CheckText(const std::string& xml, const std::string& source) {
  int line = 1;
  for (std::size_t i = 0; i < xml.size();) {
    const auto byte = static_cast<unsigned char>(xml[i]);
    const int length = byte < 0x80           ? 1
                       : (byte >> 5) == 0x6  ? 2
                       : (byte >> 4) == 0xE  ? 3
                       : (byte >> 3) == 0x1E ? 4
                                             : 0;
    bool ok = length > 0 && byte != 0 && i + length <= xml.size();
    for (int k = 1; ok && k < length; ++k)
      ok = (static_cast<unsigned char>(xml[i + k]) >> 6) == 0x2;
    if (!ok) {
      throw std::invalid_argument(source + ":" + std::to_string(line) + ": not UTF-8 text (byte " +
                                  std::to_string(byte) + " at offset " + std::to_string(i) + ")");
    }
    if (byte == '\n') ++line;
    i += static_cast<std::size_t>(length);
  }
}

// The tree as the file states it (link and joint names, each joint's parent and child), checked
// before urdfdom sees it: urdfdom's model holds its links through shared pointers both ways, so
// a file whose joints close a loop leaks the partial model when urdfdom rejects it. The messages
// name the line.
void CheckTree(const TiXmlElement& robot, const std::string& source) {
  auto where = [&](const TiXmlElement& e) { return source + ":" + std::to_string(e.Row()) + ": "; };
  std::map<std::string, int> links;  // name → line
  for (const TiXmlElement* l = robot.FirstChildElement("link"); l;
       l = l->NextSiblingElement("link")) {
    const char* name = l->Attribute("name");
    if (!name) throw std::invalid_argument(where(*l) + "a <link> without a name");
    if (!links.emplace(name, l->Row()).second) {
      throw std::invalid_argument(where(*l) + "link '" + name +
                                  "' is defined twice (first on line " +
                                  std::to_string(links[name]) + ")");
    }
  }
  std::map<std::string, std::string> parent_of;  // child link → parent link
  for (const TiXmlElement* j = robot.FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const std::string joint = std::string("joint '") + (name ? name : "") + "': ";
    if (!name) throw std::invalid_argument(where(*j) + "a <joint> without a name");
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const TiXmlElement* child = j->FirstChildElement("child");
    const char* parent_link = parent ? parent->Attribute("link") : nullptr;
    const char* child_link = child ? child->Attribute("link") : nullptr;
    if (!parent_link) throw std::invalid_argument(where(*j) + joint + "no <parent link=...>");
    if (!child_link) throw std::invalid_argument(where(*j) + joint + "no <child link=...>");
    if (!links.count(parent_link)) {
      throw std::invalid_argument(where(*j) + joint + "parent link '" + parent_link +
                                  "' is not defined");
    }
    if (!links.count(child_link)) {
      throw std::invalid_argument(where(*j) + joint + "child link '" + child_link +
                                  "' is not defined");
    }
    if (!parent_of.emplace(child_link, parent_link).second) {
      throw std::invalid_argument(where(*j) + joint + "link '" + child_link +
                                  "' already has a parent, '" + parent_of[child_link] +
                                  "' (a closed loop)");
    }
  }
  // Every link's chain of parents must end at a root, not come back to itself.
  for (const auto& [link, line] : links) {
    std::string at = link;
    for (std::size_t steps = 0; parent_of.count(at); ++steps) {
      at = parent_of[at];
      if (steps > links.size()) {
        throw std::invalid_argument(source + ":" + std::to_string(line) + ": link '" + link +
                                    "' is its own ancestor (a closed loop)");
      }
    }
  }
}

// Every number the description takes from the file, read here first, strictly: urdfdom reads
// "12,1" as 12 and "abc" or a missing <mass> as 0, with at most a warning. Each must be `count`
// finite numbers in C notation separated by spaces; the message names the line, the element and
// the attribute.
void CheckNumbers(const TiXmlElement& robot, const std::string& source) {
  auto numbers = [&](const TiXmlElement& e, const char* attribute, int count,
                     const std::string& who) {
    const char* text = e.Attribute(attribute);
    if (text == nullptr) return;
    const std::string value = text;
    auto fail = [&](const std::string& why) {
      throw std::invalid_argument(source + ":" + std::to_string(e.Row()) + ": " + who + "<" +
                                  e.Value() + " " + attribute + "=\"" + value + "\">: " + why);
    };
    const char* p = value.c_str();
    const char* end = p + value.size();
    int found = 0;
    for (;;) {
      while (p < end && std::isspace(static_cast<unsigned char>(*p))) ++p;
      if (p == end) break;
      const char* token = p;
      while (p < end && !std::isspace(static_cast<unsigned char>(*p))) ++p;
      double v = 0;
      const auto [stop, error] = std::from_chars(token, p, v);
      if (error != std::errc() || stop != p)
        fail("'" + std::string(token, p) + "' is not a number");
      if (!std::isfinite(v)) fail("'" + std::string(token, p) + "' is not finite");
      ++found;
    }
    if (found != count) {
      fail("expected " + std::to_string(count) + (count == 1 ? " number" : " numbers") +
           ", found " + std::to_string(found));
    }
  };
  auto require = [&](const TiXmlElement& parent, const char* child, const char* attribute,
                     const std::string& who) {
    const TiXmlElement* e = parent.FirstChildElement(child);
    if (e == nullptr || e->Attribute(attribute) == nullptr) {
      throw std::invalid_argument(source + ":" + std::to_string(parent.Row()) + ": " + who +
                                  "an <inertial> without <" + child + " " + attribute + "=...>");
    }
  };
  for (const TiXmlElement* l = robot.FirstChildElement("link"); l;
       l = l->NextSiblingElement("link")) {
    const std::string who = std::string("link '") + l->Attribute("name") + "': ";
    const TiXmlElement* inertial = l->FirstChildElement("inertial");
    if (inertial == nullptr) continue;  // a massless link, as URDF allows
    require(*inertial, "mass", "value", who);
    for (const char* moment : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"})
      require(*inertial, "inertia", moment, who);
    numbers(*inertial->FirstChildElement("mass"), "value", 1, who);
    for (const char* moment : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"})
      numbers(*inertial->FirstChildElement("inertia"), moment, 1, who);
    if (const TiXmlElement* origin = inertial->FirstChildElement("origin")) {
      numbers(*origin, "xyz", 3, who);
      numbers(*origin, "rpy", 3, who);
    }
  }
  for (const TiXmlElement* j = robot.FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    const std::string who = std::string("joint '") + j->Attribute("name") + "': ";
    if (const TiXmlElement* origin = j->FirstChildElement("origin")) {
      numbers(*origin, "xyz", 3, who);
      numbers(*origin, "rpy", 3, who);
    }
    if (const TiXmlElement* axis = j->FirstChildElement("axis")) numbers(*axis, "xyz", 3, who);
    if (const TiXmlElement* limit = j->FirstChildElement("limit")) {
      for (const char* a : {"lower", "upper", "effort", "velocity"}) numbers(*limit, a, 1, who);
    }
  }
}

// The conventions of Drake's and Gazebo's files that urdfdom refuses, made explicit in `robot`
// before urdfdom sees it: <link name="world"/> declared when a joint names it as its parent but
// no link is called so, and every revolute or prismatic joint given a <limit> with an effort and
// a velocity (0: not given). The joints left without position limits go into
// `without_position_limits`; each change is one line in `warnings`.
void AcceptCommonConventions(TiXmlElement& robot, const std::string& source,
                             std::vector<std::string>& warnings,
                             std::set<std::string>& without_position_limits) {
  bool world_declared = false;
  for (const TiXmlElement* l = robot.FirstChildElement("link"); l;
       l = l->NextSiblingElement("link")) {
    const char* name = l->Attribute("name");
    world_declared = world_declared || (name && std::string(name) == "world");
  }
  for (TiXmlElement* j = robot.FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const char* name = j->Attribute("name");
    const char* type = j->Attribute("type");
    if (!name || !type) continue;  // CheckTree and urdfdom name what is missing
    const std::string who = source + ":" + std::to_string(j->Row()) + ": joint '" + name + "': ";
    const TiXmlElement* parent = j->FirstChildElement("parent");
    const char* parent_link = parent ? parent->Attribute("link") : nullptr;
    if (!world_declared && parent_link && std::string(parent_link) == "world") {
      TiXmlElement world("link");
      world.SetAttribute("name", "world");
      robot.InsertEndChild(world);
      world_declared = true;
      warnings.push_back(who + "parent link 'world' is not declared: taken as the fixed world");
    }
    if (std::string(type) != "revolute" && std::string(type) != "prismatic") continue;
    TiXmlElement* limit = j->FirstChildElement("limit");
    const bool had_limit = limit != nullptr;
    if (!had_limit) {
      TiXmlElement unlimited("limit");
      j->InsertEndChild(unlimited);
      limit = j->FirstChildElement("limit");
    }
    std::vector<std::string> missing;
    for (const char* attribute : {"effort", "velocity"}) {
      if (!limit->Attribute(attribute)) {
        limit->SetAttribute(attribute, "0");
        missing.push_back(attribute);
      }
    }
    const bool lower = limit->Attribute("lower"), upper = limit->Attribute("upper");
    if (lower != upper)  // urdfdom would take the other as 0: [-1, 0] from lower="-1" alone
      throw std::invalid_argument(who + "<limit> gives " + (lower ? "lower" : "upper") +
                                  " but not " + (lower ? "upper" : "lower") +
                                  ": give both, or neither for a joint without position limits");
    if (!lower) {
      without_position_limits.insert(name);
      missing.insert(missing.begin(), "lower and upper");
    }
    if (missing.empty()) continue;
    std::string what;
    for (std::size_t k = 0; k < missing.size(); ++k)
      what += (k == 0 ? "" : k + 1 == missing.size() ? " and " : ", ") + missing[k];
    warnings.push_back(who + (had_limit ? "<limit> without " + what : std::string("no <limit>")) +
                       ": taken as unlimited");
  }
}

// urdfdom's model of a file the checks above passed; its messages (console_bridge, one handler
// for the process) collected into the error.
urdf::ModelInterfaceSharedPtr ParseWithUrdfdom(const std::string& xml, const std::string& source) {
  static std::mutex console_mutex;  // console_bridge's handler is process-wide
  std::lock_guard<std::mutex> lock(console_mutex);
  urdf::ModelInterfaceSharedPtr model;
  CollectMessages collect;
  console_bridge::useOutputHandler(&collect);
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    collect.errors += (collect.errors.empty() ? "" : "; ") + std::string(e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    throw std::invalid_argument(
        source + ": invalid URDF: " +
        (collect.errors.empty() ? std::string("urdfdom rejected it") : collect.errors));
  }
  return model;
}

}  // namespace

RobotDescription ParseUrdf(const std::string& xml, const std::string& source,
                           const UrdfOptions& options) {
  CheckText(xml, source);
  // Well-formedness first, with TinyXML's line number (urdfdom would only say "error parsing XML").
  TiXmlDocument doc;
  doc.Parse(xml.c_str());
  if (doc.Error()) {
    std::ostringstream msg;
    msg << source << ":" << doc.ErrorRow() << ": malformed XML: " << doc.ErrorDesc();
    throw std::invalid_argument(msg.str());
  }
  TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw std::invalid_argument(source + ": no <robot> element: not a URDF file");
  std::vector<std::string> warnings;
  std::set<std::string> without_position_limits;
  AcceptCommonConventions(*robot, source, warnings, without_position_limits);
  CheckTree(*robot, source);  // names every link and joint, which CheckNumbers relies on
  CheckNumbers(*robot, source);
  // The file's order of joints, which urdfdom (a map by name) does not keep.
  std::map<std::string, int> file_order;
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j;
       j = j->NextSiblingElement("joint")) {
    if (const char* name = j->Attribute("name"))
      file_order.emplace(name, static_cast<int>(file_order.size()));
  }

  TiXmlPrinter explicit_xml;
  doc.Accept(&explicit_xml);
  const urdf::ModelInterfaceSharedPtr model = ParseWithUrdfdom(explicit_xml.CStr(), source);
  RobotDescription d;
  d.name = model->getName();
  d.source = source;
  d.gravity_m_s2 = options.gravity_m_s2;
  d.warnings = warnings;
  const urdf::LinkConstSharedPtr root = model->getRoot();
  if (!root) throw std::invalid_argument(source + ": no root link");
  d.root_link = root->name;
  d.links.push_back(DescribeLink(*root));
  // Depth first from the root (each joint, then the subtree it moves), children in file order.
  std::vector<std::pair<urdf::LinkConstSharedPtr, std::size_t>> path{
      {root, 0}};  // link, next child
  std::map<std::string, std::vector<urdf::JointSharedPtr>> sorted_children;
  while (!path.empty()) {
    auto& [link, next] = path.back();
    auto& children = sorted_children[link->name];
    if (next == 0) {
      children = link->child_joints;
      std::sort(children.begin(), children.end(), [&](const auto& a, const auto& b) {
        return file_order[a->name] < file_order[b->name];
      });
    }
    if (next == children.size()) {
      path.pop_back();
      continue;
    }
    const urdf::JointSharedPtr& joint = children[next++];
    d.joints.push_back(DescribeJoint(*joint, source, without_position_limits));
    // CheckTree made sure the child exists and has this one parent, so the walk ends.
    const urdf::LinkConstSharedPtr child = model->getLink(joint->child_link_name);
    d.links.push_back(DescribeLink(*child));
    path.emplace_back(child, 0);
  }
  // Links urdfdom knows but the tree does not reach.
  for (const auto& [name, link] : model->links_) {
    if (!d.FindLink(name))
      throw std::invalid_argument(source + ": link '" + name +
                                  "' is not connected to the root link '" + d.root_link + "'");
  }
  d.Validate();
  return d;
}

RobotDescription LoadUrdf(const std::string& path, const UrdfOptions& options) {
  std::error_code ignored;
  if (std::filesystem::is_directory(path, ignored))
    throw std::invalid_argument(path + ": is a folder, not a URDF file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::invalid_argument(path + ": cannot open the URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  return ParseUrdf(text.str(), path, options);
}

}  // namespace blocksim
