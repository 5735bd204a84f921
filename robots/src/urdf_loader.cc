// URDF -> RobotModel. Two passes over the document:
//  1. tinyxml2 (urdfdom's own XML parser) checks what urdfdom reports only as a
//     console message and a null model, so that every error names the file, the
//     line and the element: syntax, duplicate names, dangling joint ends, several
//     parents or loops, non-finite numbers, missing meshes. It also reads
//     <contact><lateral_friction>, which urdfdom ignores.
//  2. urdfdom parses the validated text into its model, which is converted here.
#include <algorithm>
#include <cmath>
#include <limits>
#include <cstdlib>
#include <deque>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <tinyxml2.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>

#include "faultline/robots/robot_model.h"
#include "mesh_loader.h"

namespace faultline::robots {
namespace {

namespace fs = std::filesystem;

// Attributes whose values are numbers (or lists of numbers) in URDF.
const std::set<std::string> kNumericAttributes = {
    "xyz", "rpy", "size", "radius", "length", "value", "lower", "upper", "effort", "velocity",
    "ixx", "ixy", "ixz", "iyy", "iyz", "izz", "scale", "damping", "friction", "rgba", "multiplier", "offset"};

struct Context {
  std::string source;
  [[noreturn]] void Fail(const tinyxml2::XMLElement* element, const std::string& message) const {
    std::ostringstream out;
    out << source;
    if (element != nullptr) out << ":" << element->GetLineNum();
    out << ": " << message;
    throw UrdfError(out.str());
  }
};

std::string Describe(const tinyxml2::XMLElement* element) {
  // The nearest enclosing <link> or <joint>, which is how a user finds the error.
  for (const tinyxml2::XMLElement* e = element; e != nullptr;
       e = e->Parent() != nullptr ? e->Parent()->ToElement() : nullptr) {
    const std::string tag = e->Name();
    if (tag == "link" || tag == "joint") {
      const char* name = e->Attribute("name");
      return tag + " '" + (name != nullptr ? name : "?") + "'";
    }
  }
  return "robot";
}

void CheckNumbers(const Context& ctx, const tinyxml2::XMLElement* element) {
  for (const tinyxml2::XMLAttribute* a = element->FirstAttribute(); a != nullptr; a = a->Next()) {
    if (kNumericAttributes.count(a->Name()) == 0) continue;
    std::istringstream in(a->Value());
    std::string token;
    int count = 0;
    while (in >> token) {
      char* end = nullptr;
      const double v = std::strtod(token.c_str(), &end);
      if (end == token.c_str() || *end != '\0' || !std::isfinite(v)) {
        ctx.Fail(element, Describe(element) + ": <" + element->Name() + "> attribute '" + a->Name() +
                              "' = '" + a->Value() + "' is not a finite number");
      }
      ++count;
    }
    if (count == 0) {
      ctx.Fail(element, Describe(element) + ": <" + element->Name() + "> attribute '" + a->Name() +
                            "' is empty");
    }
  }
  for (const tinyxml2::XMLElement* c = element->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
    CheckNumbers(ctx, c);
  }
}

std::string RequiredName(const Context& ctx, const tinyxml2::XMLElement* element) {
  const char* name = element->Attribute("name");
  if (name == nullptr || std::string(name).empty()) {
    ctx.Fail(element, std::string("<") + element->Name() + "> has no name");
  }
  return name;
}

std::string ChildLinkAttribute(const Context& ctx, const tinyxml2::XMLElement* joint, const char* tag) {
  const tinyxml2::XMLElement* e = joint->FirstChildElement(tag);
  const char* link = e != nullptr ? e->Attribute("link") : nullptr;
  if (link == nullptr) ctx.Fail(joint, Describe(joint) + ": missing <" + tag + " link=\"...\"/>");
  return link;
}

struct XmlFacts {
  std::vector<std::string> link_order;  // breadth-first from the root
  std::map<std::string, double> friction;
  std::map<std::string, int> link_line;
  std::set<std::string> joint_names;
};

XmlFacts ValidateXml(const Context& ctx, const std::string& xml) {
  tinyxml2::XMLDocument doc;
  if (doc.Parse(xml.c_str(), xml.size()) != tinyxml2::XML_SUCCESS) {
    std::ostringstream out;
    out << ctx.source << ":" << doc.ErrorLineNum() << ": XML syntax error: " << doc.ErrorStr();
    throw UrdfError(out.str());
  }
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (robot == nullptr) ctx.Fail(doc.RootElement(), "no <robot> root element");
  CheckNumbers(ctx, robot);

  XmlFacts facts;
  std::vector<std::string> links;
  for (const auto* l = robot->FirstChildElement("link"); l != nullptr; l = l->NextSiblingElement("link")) {
    const std::string name = RequiredName(ctx, l);
    if (facts.link_line.count(name) != 0) ctx.Fail(l, "link '" + name + "' is defined twice");
    facts.link_line[name] = l->GetLineNum();
    links.push_back(name);
    if (const auto* contact = l->FirstChildElement("contact")) {
      if (const auto* f = contact->FirstChildElement("lateral_friction")) {
        const double mu = f->DoubleAttribute("value", -1.0);
        if (mu < 0.0) ctx.Fail(f, "link '" + name + "': lateral_friction must be a value >= 0");
        facts.friction[name] = mu;
      }
    }
  }
  if (links.empty()) ctx.Fail(robot, "robot has no <link>");

  std::map<std::string, std::string> parent_of;       // child link -> joint name
  std::map<std::string, std::vector<std::string>> children;  // parent link -> child links
  std::set<std::string>& joint_names = facts.joint_names;
  for (const auto* j = robot->FirstChildElement("joint"); j != nullptr; j = j->NextSiblingElement("joint")) {
    const std::string name = RequiredName(ctx, j);
    if (!joint_names.insert(name).second) ctx.Fail(j, "joint '" + name + "' is defined twice");
    const std::string parent = ChildLinkAttribute(ctx, j, "parent");
    const std::string child = ChildLinkAttribute(ctx, j, "child");
    for (const std::string& l : {parent, child}) {
      if (facts.link_line.count(l) == 0) ctx.Fail(j, "joint '" + name + "' refers to missing link '" + l + "'");
    }
    if (parent_of.count(child) != 0) {
      ctx.Fail(j, "joint '" + name + "': link '" + child + "' already has parent joint '" + parent_of[child] +
                      "' (a URDF must be a tree; this closes a loop)");
    }
    parent_of[child] = name;
    children[parent].push_back(child);
    const char* type = j->Attribute("type");
    const std::string t = type != nullptr ? type : "";
    if (t != "fixed" && t != "revolute" && t != "continuous" && t != "prismatic") {
      ctx.Fail(j, "joint '" + name + "': type '" + t +
                      "' is not supported (expected fixed, revolute, continuous or prismatic)");
    }
    if (t == "revolute" || t == "prismatic") {
      const auto* limit = j->FirstChildElement("limit");
      if (limit == nullptr) ctx.Fail(j, "joint '" + name + "': a " + t + " joint needs <limit>");
      if (limit->DoubleAttribute("lower", 0.0) > limit->DoubleAttribute("upper", 0.0)) {
        ctx.Fail(limit, "joint '" + name + "': limit lower > upper");
      }
    }
  }

  std::vector<std::string> roots;
  for (const std::string& l : links) {
    if (parent_of.count(l) == 0) roots.push_back(l);
  }
  if (roots.size() != 1) {
    std::string list;
    for (const auto& r : roots) list += (list.empty() ? "" : ", ") + r;
    ctx.Fail(robot, roots.empty() ? std::string("no root link: the joints form a loop")
                                  : "several root links (" + list + "); links must form one tree");
  }
  std::deque<std::string> queue = {roots.front()};
  while (!queue.empty()) {
    const std::string l = queue.front();
    queue.pop_front();
    facts.link_order.push_back(l);
    for (const auto& c : children[l]) queue.push_back(c);
  }
  if (facts.link_order.size() != links.size()) {
    for (const std::string& l : links) {
      if (std::find(facts.link_order.begin(), facts.link_order.end(), l) == facts.link_order.end()) {
        ctx.Fail(robot, "link '" + l + "' (line " + std::to_string(facts.link_line[l]) +
                            ") is not connected to root '" + roots.front() + "': its joints form a loop");
      }
    }
  }
  return facts;
}

Eigen::Isometry3d ToIsometry(const urdf::Pose& pose) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  X.linear() = Eigen::Quaterniond(pose.rotation.w, pose.rotation.x, pose.rotation.y, pose.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  return X;
}

Geometry ConvertGeometry(const Context& ctx, const std::string& link, const urdf::Geometry& g,
                         const urdf::Pose& origin, const std::string& base_dir, const LoadOptions& options) {
  Geometry out;
  out.X_LG = ToIsometry(origin);
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      out.shape = GeometryShape::kBox;
      out.size_m = Eigen::Vector3d(b.dim.x, b.dim.y, b.dim.z);
      break;
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      out.shape = GeometryShape::kCylinder;
      out.size_m = Eigen::Vector3d(c.radius, c.radius, c.length);
      break;
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(g);
      out.shape = GeometryShape::kSphere;
      out.size_m = Eigen::Vector3d::Constant(s.radius);
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& m = static_cast<const urdf::Mesh&>(g);
      out.shape = GeometryShape::kMesh;
      out.size_m = Eigen::Vector3d(m.scale.x, m.scale.y, m.scale.z);
      const auto path = ResolveMeshPath(m.filename, base_dir, options);
      if (!path) {
        throw UrdfError(ctx.source + ": link '" + link + "': mesh '" + m.filename +
                        "' not found (searched the URDF's directory, LoadOptions::package_dirs and "
                        "FAULTLINE_ROBOT_PATH)");
      }
      out.mesh_path = *path;
      try {
        out.mesh_vertices = internal::LoadMeshTriangles(*path);
      } catch (const std::runtime_error& e) {
        throw UrdfError(ctx.source + ": link '" + link + "': " + e.what());
      }
      break;
    }
  }
  if ((out.size_m.array() <= 0.0).any()) {
    throw UrdfError(ctx.source + ": link '" + link + "': geometry sizes must be positive");
  }
  return out;
}

Link ConvertLink(const Context& ctx, const urdf::Link& l, const XmlFacts& facts, const std::string& base_dir,
                 const LoadOptions& options) {
  Link out;
  out.name = l.name;
  if (auto it = facts.friction.find(l.name); it != facts.friction.end()) out.lateral_friction = it->second;
  if (l.inertial) {
    const urdf::Inertial& in = *l.inertial;
    if (in.mass < 0.0) throw UrdfError(ctx.source + ": link '" + l.name + "': negative mass");
    out.mass_kg = in.mass;
    Eigen::Matrix3d I_L;  // inertia about the COM, in the <inertial> origin's axes
    I_L << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(I_L);
    const Eigen::Vector3d d = eig.eigenvalues();
    // A rigid body's principal moments are non-negative and obey the triangle inequality.
    if (in.mass > 0.0 && (d.minCoeff() < 0.0 || d(0) + d(1) < d(2) * (1.0 - 1e-9))) {
      throw UrdfError(ctx.source + ": link '" + l.name + "': inertia tensor is not physical");
    }
    Eigen::Matrix3d R = eig.eigenvectors();
    if (R.determinant() < 0.0) R.col(2) = -R.col(2);
    out.X_LI = ToIsometry(in.origin);
    out.X_LI.linear() = out.X_LI.linear() * R;
    out.inertia_diag_kgm2 = d;
  }
  for (const auto& v : l.visual_array) {
    if (!v || !v->geometry) continue;
    Geometry g = ConvertGeometry(ctx, l.name, *v->geometry, v->origin, base_dir, options);
    if (v->material) {
      g.rgb = Eigen::Vector3f(v->material->color.r, v->material->color.g, v->material->color.b);
    }
    out.visuals.push_back(std::move(g));
  }
  for (const auto& c : l.collision_array) {
    if (!c || !c->geometry) continue;
    out.collisions.push_back(ConvertGeometry(ctx, l.name, *c->geometry, c->origin, base_dir, options));
  }
  return out;
}

// A joint moves its child link and everything fixed to it: that body needs a positive mass
// (a massless body has no dynamics, and Bullet divides by it); so does the robot as a
// whole. Links fixed to the root, such as sensor frames, may be massless.
void CheckMovedBodiesHaveMass(const RobotModel& model) {
  // Mass of each link with its fixed-joint descendants; children come after their parents.
  std::vector<double> body(model.links.size(), 0.0);
  for (std::size_t i = model.links.size(); i-- > 0;) {
    body[i] += model.links[i].mass_kg;
    const int j = model.links[i].parent_joint;
    if (j >= 0 && model.joints[static_cast<std::size_t>(j)].type == JointType::kFixed) {
      body[static_cast<std::size_t>(model.joints[static_cast<std::size_t>(j)].parent_link)] += body[i];
    }
  }
  double total = 0.0;
  for (const Link& l : model.links) total += l.mass_kg;
  if (!(total > 0.0)) throw UrdfError(model.source + ": no link has a mass (every <inertial> is zero or missing)");
  for (const Joint& j : model.joints) {
    if (j.type == JointType::kFixed || body[static_cast<std::size_t>(j.child_link)] > 0.0) continue;
    throw UrdfError(model.source + ": joint '" + j.name + "' moves link '" +
                    model.links[static_cast<std::size_t>(j.child_link)].name +
                    "', which has no mass (nor anything fixed to it): give it an <inertial> with a positive mass");
  }
}

}  // namespace

int RobotModel::LinkIndex(const std::string& link_name) const {
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].name == link_name) return static_cast<int>(i);
  }
  throw std::out_of_range("robot '" + name + "' has no link '" + link_name + "'");
}

int RobotModel::JointIndex(const std::string& joint_name) const {
  for (std::size_t i = 0; i < joints.size(); ++i) {
    if (joints[i].name == joint_name) return static_cast<int>(i);
  }
  throw std::out_of_range("robot '" + name + "' has no joint '" + joint_name + "'");
}

std::optional<std::string> ResolveMeshPath(const std::string& filename, const std::string& base_dir,
                                           const LoadOptions& options) {
  const std::string kPackage = "package://";
  std::vector<fs::path> candidates;
  if (filename.rfind(kPackage, 0) == 0) {
    const std::string rest = filename.substr(kPackage.size());
    std::vector<std::string> dirs = options.package_dirs;
    if (const char* env = std::getenv("FAULTLINE_ROBOT_PATH")) {
      std::istringstream in(env);
      for (std::string d; std::getline(in, d, ':');) {
        if (!d.empty()) dirs.push_back(d);
      }
    }
    for (const auto& d : dirs) candidates.push_back(fs::path(d) / rest);
  } else if (filename.rfind("file://", 0) == 0) {
    candidates.push_back(filename.substr(7));
  } else if (fs::path(filename).is_absolute()) {
    candidates.push_back(filename);
  } else {
    candidates.push_back(fs::path(base_dir) / filename);
  }
  for (const auto& c : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(c, ec)) return c.lexically_normal().string();
  }
  return std::nullopt;
}

RobotModel LoadRobotModelFromString(const std::string& urdf_xml, const std::string& source_name,
                                    const std::string& base_dir, const LoadOptions& options) {
  const Context ctx{source_name};
  const XmlFacts facts = ValidateXml(ctx, urdf_xml);
  const urdf::ModelInterfaceSharedPtr parsed = urdf::parseURDF(urdf_xml);
  if (!parsed) {
    // Our checks passed, so urdfdom found something they do not cover (it printed the
    // detail through console_bridge).
    throw UrdfError(source_name + ": urdfdom rejected the document (see its message above)");
  }

  RobotModel model;
  model.name = parsed->getName();
  model.source = source_name;
  model.urdf_xml = urdf_xml;
  std::map<std::string, int> index;
  for (const std::string& name : facts.link_order) {
    const urdf::LinkConstSharedPtr link = parsed->getLink(name);
    if (!link) {
      // Our checks read the document with tinyxml2, urdfdom with TinyXML, and the two
      // decode some names differently (an unknown entity such as "&a"): refuse the name
      // rather than guess which link urdfdom meant.
      throw UrdfError(source_name + ":" + std::to_string(facts.link_line.at(name)) + ": link '" + name +
                      "': urdfdom's XML parser reads this name differently (write names without '&')");
    }
    index[name] = static_cast<int>(model.links.size());
    model.links.push_back(ConvertLink(ctx, *link, facts, base_dir, options));
    if (!link->parent_joint) continue;
    const urdf::Joint& j = *link->parent_joint;
    Joint out;
    out.name = j.name;
    const auto parent = index.find(j.parent_link_name);
    if (parent == index.end()) {
      throw UrdfError(source_name + ": joint '" + j.name + "': urdfdom's XML parser reads its parent link '" +
                      j.parent_link_name + "' differently (write names without '&')");
    }
    out.parent_link = parent->second;
    out.child_link = index.at(name);
    out.X_PJ = ToIsometry(j.parent_to_joint_origin_transform);
    out.axis = Eigen::Vector3d(j.axis.x, j.axis.y, j.axis.z);
    switch (j.type) {
      case urdf::Joint::REVOLUTE: out.type = JointType::kRevolute; break;
      case urdf::Joint::CONTINUOUS: out.type = JointType::kContinuous; break;
      case urdf::Joint::PRISMATIC: out.type = JointType::kPrismatic; break;
      default: out.type = JointType::kFixed; break;
    }
    if (out.type != JointType::kFixed) {
      if (out.axis.norm() < 1e-9) throw UrdfError(source_name + ": joint '" + j.name + "': zero axis");
      out.axis.normalize();
    }
    if (j.limits) {
      out.lower = j.limits->lower;
      out.upper = j.limits->upper;
      out.effort = j.limits->effort;
      out.velocity = j.limits->velocity;
    }
    if (j.mimic) {
      if (facts.joint_names.count(j.mimic->joint_name) == 0) {
        throw UrdfError(source_name + ": joint '" + j.name + "': mimics missing joint '" + j.mimic->joint_name + "'");
      }
      out.mimic_joint = j.mimic->joint_name;
      out.mimic_multiplier = j.mimic->multiplier;
      out.mimic_offset = j.mimic->offset;
    }
    if (out.type == JointType::kContinuous) {
      out.lower = -std::numeric_limits<double>::infinity();
      out.upper = std::numeric_limits<double>::infinity();
    }
    if (out.type != JointType::kFixed && (out.effort <= 0.0 || out.velocity <= 0.0)) {
      throw UrdfError(source_name + ": joint '" + j.name + "': limit effort and velocity must be positive");
    }
    model.links.back().parent_joint = static_cast<int>(model.joints.size());
    model.joints.push_back(out);
  }
  CheckMovedBodiesHaveMass(model);
  return model;
}

RobotModel LoadRobotModel(const std::string& urdf_path, const LoadOptions& options) {
  std::ifstream in(urdf_path, std::ios::binary);
  if (!in) throw UrdfError(urdf_path + ": cannot open URDF file");
  std::ostringstream text;
  text << in.rdbuf();
  const std::string base_dir = fs::absolute(fs::path(urdf_path)).parent_path().string();
  return LoadRobotModelFromString(text.str(), urdf_path, base_dir, options);
}

}  // namespace faultline::robots
