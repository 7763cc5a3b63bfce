// RobotArm: the only translation unit that compiles Pinocchio's headers.
//
// Compile time: every Pinocchio algorithm is called with Eigen::Ref<const VectorXd> arguments,
// the types libpinocchio_default instantiates explicitly (its headers declare those
// instantiations extern under PINOCCHIO_ENABLE_TEMPLATE_INSTANTIATION, which its CMake target
// defines). Called with VectorXd directly, this file would instantiate ABA, RNEA and CRBA itself:
// about 90 s and 3 GB of compiler memory instead of about 12 s and 1 GB.
#include "neurocore/robot_arm.hpp"

#include <sys/stat.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <boost/property_tree/detail/rapidxml.hpp>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <pinocchio/algorithm/aba.hpp>
#include <pinocchio/algorithm/crba.hpp>
#include <pinocchio/algorithm/joint-configuration.hpp>
#include <pinocchio/algorithm/model.hpp>
#include <pinocchio/algorithm/rnea.hpp>
#include <pinocchio/multibody/data.hpp>
#include <pinocchio/multibody/model.hpp>
#include <pinocchio/parsers/urdf.hpp>
#include <set>
#include <stdexcept>
#include <utility>
#include <variant>
#include <vector>

#include "check.hpp"
#include "model_file.hpp"
#include "robot_model.hpp"
#include "serial_aba.hpp"

namespace neurocore {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;
using CRef = Eigen::Ref<const VectorXd>;

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

// F(q') into out (sized n): the friction of every plant.
void friction_into(const RobotArmConfig& c, const VectorXd& qd, VectorXd& out) noexcept {
  detail::friction_into(c.friction_model, c.friction_epsilon, c.nu, c.kappa, qd, out);
}

}  // namespace

void RobotArmConfig::validate() const {
  check::nonnegative("RobotArmConfig.nu", nu);
  check::nonnegative("RobotArmConfig.kappa", kappa);
  check::positive("RobotArmConfig.friction_epsilon", friction_epsilon);
  check::enum_value("RobotArmConfig.friction_model", friction_model, {"sign", "smooth"});
  check::enum_value("RobotArmConfig.dynamics", dynamics, {"automatic", "pinocchio"});
  check::nonnegative("RobotArmConfig.payload_mass", payload_mass);
  check::finite("RobotArmConfig.payload_offset", payload_offset);
  // finite is not enough: a payload 1e300 m out overflows its inertia m r² into inf, and the
  // run diverged on its first tick without a word
  if (payload_mass > RobotArm::kMaxPayloadMass)
    check::fail("RobotArmConfig.payload_mass",
                "at most " + check::format(RobotArm::kMaxPayloadMass) + " kg",
                check::format(payload_mass));
  if (payload_offset.norm() > RobotArm::kMaxPayloadOffset)
    check::fail("RobotArmConfig.payload_offset",
                "at most " + check::format(RobotArm::kMaxPayloadOffset) + " m from its frame",
                check::format(Eigen::MatrixXd(payload_offset.transpose())));
  std::set<std::string> seen;
  for (const auto& name : locked_joints) {
    if (name.empty()) check::fail("RobotArmConfig.locked_joints", "joint names", "an empty name");
    if (!seen.insert(name).second)
      check::fail("RobotArmConfig.locked_joints", "distinct joint names", "'" + name + "' twice");
  }
}

// The model as a serial chain for detail::SerialAbaT: every joint's placement, axis, body
// inertia (the payload and the bodies of locked and fixed joints already merged into it by
// prepare() and Pinocchio's URDF parser) and armature, and the gravity. nullopt when it is no
// serial chain of revolute and prismatic joints, with why in reason.
std::optional<detail::SerialChain> serial_chain(const pinocchio::Model& model,
                                                std::string& reason) {
  detail::SerialChain chain;
  for (pinocchio::JointIndex j = 1; j < static_cast<pinocchio::JointIndex>(model.njoints); ++j) {
    const pinocchio::JointIndex parent = model.parents[j];
    if (parent != j - 1) {
      reason = "joint '" + model.names[j] + "' hangs from " +
               (parent == 0 ? std::string("the base") : "joint '" + model.names[parent] + "'") +
               ", not from the joint before it ('" + model.names[j - 1] +
               "'): the model is a tree, not a serial chain";
      return std::nullopt;
    }
    const pinocchio::JointModel& joint = model.joints[j];
    const std::string type = joint.shortname();
    detail::SerialJoint s;
    s.prismatic = type.rfind("JointModelP", 0) == 0;
    if (type == "JointModelRX" || type == "JointModelPX") {
      s.axis = Eigen::Vector3d::UnitX();
    } else if (type == "JointModelRY" || type == "JointModelPY") {
      s.axis = Eigen::Vector3d::UnitY();
    } else if (type == "JointModelRZ" || type == "JointModelPZ") {
      s.axis = Eigen::Vector3d::UnitZ();
    } else if (type == "JointModelRevoluteUnaligned") {
      s.axis = boost::get<pinocchio::JointModelRevoluteUnaligned>(joint.toVariant()).axis;
    } else if (type == "JointModelPrismaticUnaligned") {
      s.axis = boost::get<pinocchio::JointModelPrismaticUnaligned>(joint.toVariant()).axis;
    } else {
      reason =
          "joint '" + model.names[j] + "' is a " + type + ", not a revolute or prismatic joint";
      return std::nullopt;
    }
    s.rotation = model.jointPlacements[j].rotation();
    s.translation = model.jointPlacements[j].translation();
    s.mass = model.inertias[j].mass();
    s.com = model.inertias[j].lever();
    s.inertia = model.inertias[j].inertia().matrix();
    s.armature = model.armature[joint.idx_v()];
    chain.joints.push_back(s);
  }
  chain.gravity.head<3>() = model.gravity.linear();
  chain.gravity.tail<3>() = model.gravity.angular();
  reason =
      "a serial chain of " + std::to_string(chain.joints.size()) + " revolute and prismatic joints";
  return chain;
}

// The serial-chain dynamics, of the joint count when neurocore is compiled for it (2, 6, 7;
// the loops then have fixed bounds), else Dynamic; monostate: pinocchio::aba.
using SerialAba = std::variant<std::monostate, detail::SerialAbaT<2>, detail::SerialAbaT<6>,
                               detail::SerialAbaT<7>, detail::SerialAbaT<Dynamic>>;

SerialAba make_serial_aba(const pinocchio::Model& model, RobotDynamics dynamics,
                          std::string& reason) {
  if (dynamics == RobotDynamics::pinocchio) {
    reason = "RobotArmConfig.dynamics is pinocchio";
    return std::monostate{};
  }
  const std::optional<detail::SerialChain> chain = serial_chain(model, reason);
  if (!chain) return std::monostate{};
  switch (chain->joints.size()) {
    case 2:
      return SerialAba(std::in_place_index<1>, *chain);
    case 6:
      return SerialAba(std::in_place_index<2>, *chain);
    case 7:
      return SerialAba(std::in_place_index<3>, *chain);
    default:
      return SerialAba(std::in_place_index<4>, *chain);
  }
}

// The model is immutable once built and shared by every copy of a RobotArm (Pinocchio's
// Model/Data split: the Model describes the robot, a Data is one computation's workspace), so
// a copy per run costs a Data, not a deep copy of the model.
struct RobotArm::Impl {
  std::shared_ptr<const pinocchio::Model> model;
  std::shared_ptr<const std::string> urdf;  // the text parsed, shared like the model
  pinocchio::Data data;                     // this copy's own
  RobotArmConfig config;
  std::vector<std::string> joint_names;
  int n = 0;
  VectorXd lower, upper, velocity, effort;
  VectorXd tau_net;             // accel()'s workspace, sized at construction
  std::string dynamics_reason;  // before serial, whose construction writes it
  SerialAba serial;             // this copy's own workspace too

  Impl(pinocchio::Model m, RobotArmConfig c)
      : model(std::make_shared<const pinocchio::Model>(std::move(m))),
        data(*model),
        config(std::move(c)),
        n(model->nv),
        serial(make_serial_aba(*model, config.dynamics, dynamics_reason)) {
    for (pinocchio::JointIndex j = 1; j < static_cast<pinocchio::JointIndex>(model->njoints); ++j)
      joint_names.push_back(model->names[j]);
    lower = model->lowerPositionLimit;
    upper = model->upperPositionLimit;
    velocity = model->upperVelocityLimit;
    effort = model->upperEffortLimit;
    tau_net.setZero(n);
  }
  // a copy shares the model and builds its own Data
  Impl(const Impl& other)
      : model(other.model),
        urdf(other.urdf),
        data(*model),
        config(other.config),
        joint_names(other.joint_names),
        n(other.n),
        lower(other.lower),
        upper(other.upper),
        velocity(other.velocity),
        effort(other.effort),
        tau_net(other.tau_net),
        dynamics_reason(other.dynamics_reason),
        serial(other.serial) {}
  Impl& operator=(const Impl&) = delete;

  // q'' = M⁻¹ (τ − C q' − G − F) into out, by ABA; q, v, tau have n entries. Friction is
  // neurocore's, subtracted from τ here, so that either ABA sees only rigid-body terms.
  // pinocchio::aba's WORLD convention measured ~15 % faster than LOCAL on the UR5
  // (bench/bench_robot.cpp); the serial one works in each joint's frame (serial_aba.hpp).
  [[gnu::always_inline]] inline void accel(const VectorXd& q, const VectorXd& v,
                                           const VectorXd& tau, VectorXd& out) noexcept {
    friction_into(config, v, tau_net);
    tau_net = tau - tau_net;
    // get_if, not std::visit, which may throw bad_variant_access
    switch (serial.index()) {
      case 1:
        return std::get_if<1>(&serial)->forward(q, v, tau_net, out);
      case 2:
        return std::get_if<2>(&serial)->forward(q, v, tau_net, out);
      case 3:
        return std::get_if<3>(&serial)->forward(q, v, tau_net, out);
      case 4:
        return std::get_if<4>(&serial)->forward(q, v, tau_net, out);
      default:
        break;
    }
    pinocchio::aba(*model, data, CRef(q), CRef(v), CRef(tau_net), pinocchio::Convention::WORLD);
    out = data.ddq;
  }

  void expect_size(const char* what, const char* arg, const VectorXd& v) const {
    if (v.size() != n)
      throw std::invalid_argument(std::string("RobotArm.") + what + ": " + arg + " has " +
                                  std::to_string(v.size()) + " values, expected " +
                                  std::to_string(n) + " (one per joint)");
  }
};

namespace {

// The model of `full` with config's locked joints removed and its payload added, or
// ConfigError naming what does not fit.
pinocchio::Model prepare(const pinocchio::Model& full, RobotArmConfig& config) {
  config.validate();
  std::vector<pinocchio::JointIndex> locked;
  std::vector<std::string> all_names(full.names.begin() + 1, full.names.end());
  for (const auto& name : config.locked_joints) {
    if (!full.existJointName(name))
      check::fail("RobotArmConfig.locked_joints",
                  "names of the URDF's joints (" + join(all_names) + ")", "'" + name + "'");
    locked.push_back(full.getJointId(name));
  }
  pinocchio::Model model;
  if (locked.empty())
    model = full;
  else
    pinocchio::buildReducedModel(full, locked, pinocchio::neutral(full), model);

  if (model.njoints < 2)
    throw ConfigError("RobotArm: the URDF '" + full.name + "' has no movable joint left" +
                      (locked.empty() ? "" : " after locking RobotArmConfig.locked_joints"));
  for (pinocchio::JointIndex j = 1; j < static_cast<pinocchio::JointIndex>(model.njoints); ++j) {
    const auto& joint = model.joints[j];
    if (joint.nq() != 1 || joint.nv() != 1)
      throw ConfigError("RobotArm: joint '" + model.names[j] + "' (" + joint.shortname() +
                        ") has " + std::to_string(joint.nq()) + " position and " +
                        std::to_string(joint.nv()) +
                        " velocity coordinates; only 1-DoF revolute, continuous and prismatic "
                        "joints are supported: lock it with RobotArmConfig.locked_joints");
  }
  const int n = model.nv;
  std::vector<std::string> names(model.names.begin() + 1, model.names.end());
  for (auto [field, v] : {std::pair{"RobotArmConfig.nu", &config.nu},
                          std::pair{"RobotArmConfig.kappa", &config.kappa}}) {
    if (v->size() == 0) {
      v->setZero(n);
    } else if (v->size() != n) {
      throw ConfigError(std::string(field) + ": expected " + std::to_string(n) +
                        " values (one per joint: " + join(names) + "), got " +
                        std::to_string(v->size()));
    }
  }

  // The payload: a point mass on the body of the frame's parent joint.
  pinocchio::FrameIndex frame = model.frames.size();
  if (config.payload_frame.empty()) {
    const auto last = static_cast<pinocchio::JointIndex>(model.njoints - 1);
    for (pinocchio::FrameIndex f = 0; f < model.frames.size(); ++f) {
      if (model.frames[f].type == pinocchio::BODY && model.frames[f].parentJoint == last) {
        frame = f;
        break;
      }
    }
    if (frame == model.frames.size() && config.payload_mass > 0)
      throw ConfigError("RobotArm: the last joint '" + model.names.back() +
                        "' has no child link to carry the payload: set "
                        "RobotArmConfig.payload_frame");
  } else {
    if (!model.existFrame(config.payload_frame)) {
      std::vector<std::string> frames;
      for (const auto& f : model.frames)
        if (f.type == pinocchio::BODY || f.type == pinocchio::FIXED_JOINT) frames.push_back(f.name);
      check::fail("RobotArmConfig.payload_frame",
                  "a link or frame of the URDF (" + join(frames) + ")",
                  "'" + config.payload_frame + "'");
    }
    frame = model.getFrameId(config.payload_frame);
  }
  if (config.payload_mass > 0) {
    const pinocchio::Frame& f = model.frames[frame];
    if (f.parentJoint == 0)
      check::fail("RobotArmConfig.payload_frame", "a frame that moves with a joint",
                  "'" + f.name + "', fixed to the base");
    const Eigen::Vector3d at = f.placement.act(config.payload_offset);
    model.inertias[f.parentJoint] +=
        pinocchio::Inertia(config.payload_mass, at, Eigen::Matrix3d::Zero());
  }
  return model;
}

// The URDF file's text, or ConfigError (model_file.hpp: regular files only, at most
// RobotArm::kMaxUrdfBytes).
std::string read_urdf_file(const std::string& path) {
  return check::read_model_file("RobotArm", "URDF file", path, RobotArm::kMaxUrdfBytes,
                                "RobotArm::kMaxUrdfBytes");
}

// How often <tag appears as an element in xml (comments included: an over-count only refuses
// sooner).
std::int64_t count_elements(const std::string& xml, const std::string& tag) {
  const std::string open = "<" + tag;
  std::int64_t count = 0;
  for (std::size_t at = xml.find(open); at != std::string::npos; at = xml.find(open, at + 1)) {
    const std::size_t after = at + open.size();
    if (after >= xml.size() || std::strchr(" \t\r\n/>", xml[after])) ++count;
  }
  return count;
}

// Refuses, before anything parses it, a URDF over the byte cap or with more links or joints
// than RobotArm::kMaxUrdfLinks: urdfdom and Pinocchio walk the kinematic tree recursively, so
// a chain of thousands of links would overflow the stack (a segfault, not an error). Counted
// in the text because the parse itself is what overflows (urdfdom alone, at 120 000 links of a
// 13 MB chain, under the byte cap): the one check here that cannot wait for the parsed tree.
void check_urdf_size(const std::string& xml, const std::string& what) {
  if (static_cast<std::int64_t>(xml.size()) > RobotArm::kMaxUrdfBytes)
    throw ConfigError("RobotArm: " + what + " has " + std::to_string(xml.size()) +
                      " bytes, expected at most " + std::to_string(RobotArm::kMaxUrdfBytes) +
                      " (RobotArm::kMaxUrdfBytes)");
  for (const char* tag : {"link", "joint"}) {
    const std::int64_t count = count_elements(xml, tag);
    if (count > RobotArm::kMaxUrdfLinks)
      throw ConfigError("RobotArm: " + what + " has " + std::to_string(count) + " <" + tag +
                        "> elements, expected at most " + std::to_string(RobotArm::kMaxUrdfLinks) +
                        " (RobotArm::kMaxUrdfLinks)");
  }
}

// The values urdfdom could not read. urdfdom reads a link's <inertial> (its <origin>, <mass
// value> and the six <inertia> attributes) with urdf::strToDouble and, at the first value that
// is not a number ("nan", "inf", "1,5") or that is missing, stops: the link keeps an inertial
// of zero mass and inertia, a massless link, and the parse goes on (it only logs). Its tree
// cannot tell that from a link given zero mass, so these values are read from the parsed XML
// document, element by element, as urdfdom reads them: the first <inertial> of each <link>,
// the first <origin>, <mass> and <inertia> in it. Refused, naming the link and the value.
namespace rapidxml = boost::property_tree::detail::rapidxml;
using XmlNode = rapidxml::xml_node<char>;

void check_inertials_readable(const XmlNode& robot, const std::string& what) {
  const auto bad = [&](const std::string& thing, const std::string& requirement,
                       const std::string& value) {
    throw ConfigError("RobotArm: " + what + ": " + thing + " must be " + requirement + ", got " +
                      value);
  };
  // attribute `name` of `node`, or null
  const auto attribute = [](const XmlNode& node, const char* name) -> const char* {
    const rapidxml::xml_attribute<char>* a = node.first_attribute(name);
    return a ? a->value() : nullptr;
  };
  // a number as urdfdom reads it, and finite
  const auto readable = [](const std::string& text) {
    try {
      return std::isfinite(::urdf::strToDouble(text.c_str()));
    } catch (const std::exception&) {
      return false;
    }
  };
  for (const XmlNode* link = robot.first_node("link"); link; link = link->next_sibling("link")) {
    const XmlNode* inertial = link->first_node("inertial");
    if (!inertial) continue;
    const char* name = attribute(*link, "name");
    const std::string thing = "link '" + std::string(name ? name : "") + "' <inertial>";
    if (const XmlNode* origin = inertial->first_node("origin")) {
      for (const char* attr : {"xyz", "rpy"}) {
        const char* value = attribute(*origin, attr);
        if (!value) continue;  // urdfdom's default: 0 0 0
        // urdfdom's Vector3::init: the words between single spaces, three of them
        const std::string text = value;
        int count = 0;
        bool numbers = true;
        for (std::size_t at = 0; at <= text.size();) {
          const std::size_t end = std::min(text.find(' ', at), text.size());
          if (end > at) {
            ++count;
            numbers = numbers && readable(text.substr(at, end - at));
          }
          at = end + 1;
        }
        if (!numbers || count != 3)
          bad(thing + " <origin " + attr + ">", "three finite numbers", "'" + text + "'");
      }
    }
    const XmlNode* mass = inertial->first_node("mass");
    const char* value = mass ? attribute(*mass, "value") : nullptr;
    if (!value || !readable(value))
      bad(thing + " mass", "finite and >= 0", value ? value : "nothing");
    const XmlNode* inertia = inertial->first_node("inertia");
    if (!inertia) bad(thing + " <inertia>", "given", "nothing");
    for (const char* attr : {"ixx", "ixy", "ixz", "iyy", "iyz", "izz"}) {
      const char* v = attribute(*inertia, attr);
      if (!v || !readable(v)) bad(thing + " inertia " + attr, "finite", v ? v : "nothing");
    }
  }
}

// The rigid-body data Pinocchio would take as given, from urdfdom's tree: every link's mass
// finite and >= 0, its rotational inertia finite and positive semidefinite (zero for a point
// mass or a massless link), every moving joint's axis finite and non-zero. A negative-definite
// inertia otherwise simulates with Status::ok and a mass matrix that is not positive definite.
void check_urdf_physics(const ::urdf::ModelInterface& tree, const std::string& what) {
  const auto bad = [&](const std::string& thing, const std::string& requirement,
                       const std::string& value) {
    throw ConfigError("RobotArm: " + what + ": " + thing + " must be " + requirement + ", got " +
                      value);
  };
  for (const auto& [name, link] : tree.links_) {
    if (!link || !link->inertial) continue;
    const ::urdf::Inertial& in = *link->inertial;
    const std::string thing = "link '" + name + "' <inertial>";
    if (!(std::isfinite(in.mass) && in.mass >= 0))
      bad(thing + " mass", "finite and >= 0", check::format(in.mass));
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    if (!I.allFinite()) bad(thing + " inertia", "finite", check::format(I));
    const double lowest = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(I).eigenvalues()[0];
    const double scale = I.cwiseAbs().maxCoeff();
    if (lowest < -1e-12 * scale)
      bad(thing + " inertia",
          "positive semidefinite (smallest eigenvalue " + check::format(lowest) + ")",
          check::format(I));
  }
  for (const auto& [name, joint] : tree.joints_) {
    if (!joint) continue;
    const int type = joint->type;
    if (type != ::urdf::Joint::REVOLUTE && type != ::urdf::Joint::CONTINUOUS &&
        type != ::urdf::Joint::PRISMATIC && type != ::urdf::Joint::PLANAR)
      continue;
    const Eigen::Vector3d axis(joint->axis.x, joint->axis.y, joint->axis.z);
    if (!(axis.allFinite() && axis.norm() > 0))
      bad("joint '" + name + "' <axis>", "finite and non-zero", check::format(axis));
  }
}

// A continuous joint (a revolute joint without position limits) as a revolute joint whose
// limits are ±inf: Pinocchio builds the former as RevoluteUnbounded, two position coordinates
// (cos θ, sin θ) for one velocity, and the latter as the same rotation about the same axis with
// one angle θ (RX, RY, RZ or RevoluteUnaligned: same placement, body and frames), so that
// q has one angle per joint as everywhere in neurocore and the dynamics are the same. Its
// <limit effort velocity> stay; without a <limit>, both are inf, as Pinocchio leaves them.
void unbound_continuous_joints(::urdf::ModelInterface& tree) {
  const double inf = std::numeric_limits<double>::infinity();
  for (auto& [name, joint] : tree.joints_) {
    if (!joint || joint->type != ::urdf::Joint::CONTINUOUS) continue;
    joint->type = ::urdf::Joint::REVOLUTE;
    if (!joint->limits) {
      joint->limits = std::make_shared<::urdf::JointLimits>();
      joint->limits->effort = inf;
      joint->limits->velocity = inf;
    }
    joint->limits->lower = -inf;
    joint->limits->upper = inf;
  }
}

}  // namespace

RobotArm::RobotArm(std::unique_ptr<Impl> impl)
    : AccelerationPlantT(impl->n), impl_(std::move(impl)) {}
RobotArm::RobotArm(const RobotArm& other)
    : AccelerationPlantT(other), impl_(std::make_unique<Impl>(*other.impl_)) {}
RobotArm::RobotArm(RobotArm&& other) noexcept = default;
RobotArm& RobotArm::operator=(const RobotArm& other) {
  if (this != &other) {
    AccelerationPlantT::operator=(other);
    impl_ = std::make_unique<Impl>(*other.impl_);
  }
  return *this;
}
RobotArm& RobotArm::operator=(RobotArm&& other) noexcept = default;
RobotArm::~RobotArm() = default;

namespace {

// The checked URDF text `xml` (what: where it came from, for the errors) as the model a
// RobotArm simulates: size, parse and physics checks, continuous joints as unbounded revolute
// ones, locked joints removed, the payload added, at most kMaxJoints movable joints. config is
// validated and its nu and kappa filled per joint.
pinocchio::Model model_from_urdf(const std::string& xml, const std::string& what,
                                 RobotArmConfig& config) {
  check_urdf_size(xml, what);
  const std::shared_ptr<::urdf::ModelInterface> tree = ::urdf::parseURDF(xml);
  if (!tree)
    throw ConfigError("RobotArm: cannot build a model from " + what +
                      ": not a valid URDF (urdfdom could not parse it)");
  // the XML document, parsed after urdfdom took it (tinyxml2 bounds its depth at 500, so that
  // rapidxml's recursion is bounded too), in a copy the parser writes into
  std::vector<char> text(xml.begin(), xml.end());
  text.push_back('\0');
  rapidxml::xml_document<char> document;
  try {
    document.parse<rapidxml::parse_default>(text.data());
  } catch (const std::exception& e) {
    throw ConfigError("RobotArm: cannot read " + what + " as XML: " + e.what());
  }
  if (const XmlNode* robot = document.first_node("robot")) check_inertials_readable(*robot, what);
  check_urdf_physics(*tree, what);
  unbound_continuous_joints(*tree);
  pinocchio::Model full;
  try {
    pinocchio::urdf::buildModel(tree, full);
  } catch (const std::exception& e) {
    throw ConfigError("RobotArm: cannot build a model from " + what + ": " + e.what());
  }
  pinocchio::Model model = prepare(full, config);
  if (model.nv > kMaxJoints)
    throw ConfigError("RobotArm: " + what + " has " + std::to_string(model.nv) +
                      " movable joints, expected at most " + std::to_string(kMaxJoints) +
                      " (neurocore::kMaxJoints; lock the others with "
                      "RobotArmConfig.locked_joints)");
  return model;
}

std::string file_what(const std::string& path) {
  return "the URDF file '" + path + "'";
}

}  // namespace

// RobotNominalModel builds its model through these, so that it gets the same checks
pinocchio::Model detail::robot_model_from_urdf_file(const std::string& path,
                                                    RobotArmConfig& config) {
  return model_from_urdf(read_urdf_file(path), file_what(path), config);
}

pinocchio::Model detail::robot_model_from_urdf_string(const std::string& urdf_xml,
                                                      RobotArmConfig& config) {
  return model_from_urdf(urdf_xml, "the URDF text", config);
}

RobotArm RobotArm::from_urdf_file(const std::string& path, const RobotArmConfig& config) {
  return from_urdf(read_urdf_file(path), file_what(path), config);
}

RobotArm RobotArm::from_urdf_string(const std::string& urdf_xml, const RobotArmConfig& config) {
  return from_urdf(urdf_xml, "the URDF text", config);
}

RobotArm RobotArm::from_urdf(const std::string& xml, const std::string& what,
                             const RobotArmConfig& config) {
  RobotArmConfig c = config;
  pinocchio::Model model = model_from_urdf(xml, what, c);
  auto impl = std::make_unique<Impl>(std::move(model), std::move(c));
  impl->urdf = std::make_shared<const std::string>(xml);
  return RobotArm(std::move(impl));
}

const char* RobotArm::pinocchio_version() noexcept {
  return PINOCCHIO_VERSION;
}

int RobotArm::n_joints() const noexcept {
  return impl_->n;
}
const std::vector<std::string>& RobotArm::joint_names() const noexcept {
  return impl_->joint_names;
}
const std::string& RobotArm::name() const noexcept {
  return impl_->model->name;
}
const std::string& RobotArm::urdf_xml() const noexcept {
  return *impl_->urdf;
}
const void* RobotArm::shared_model() const noexcept {
  return impl_->model.get();
}
const RobotArmConfig& RobotArm::config() const noexcept {
  return impl_->config;
}
const char* RobotArm::dynamics() const noexcept {
  return impl_->serial.index() == 0 ? "pinocchio" : "serial_aba";
}
const std::string& RobotArm::dynamics_reason() const noexcept {
  return impl_->dynamics_reason;
}
const VectorXd& RobotArm::position_lower_limit() const noexcept {
  return impl_->lower;
}
const VectorXd& RobotArm::position_upper_limit() const noexcept {
  return impl_->upper;
}
const VectorXd& RobotArm::velocity_limit() const noexcept {
  return impl_->velocity;
}
const VectorXd& RobotArm::effort_limit() const noexcept {
  return impl_->effort;
}

VectorXd RobotArm::friction(const VectorXd& qd) const {
  impl_->expect_size("friction", "qd", qd);
  VectorXd f(impl_->n);
  friction_into(impl_->config, qd, f);
  return f;
}

VectorXd RobotArm::forward_dynamics(const VectorXd& q, const VectorXd& qd, const VectorXd& tau) {
  Impl& s = *impl_;
  s.expect_size("forward_dynamics", "q", q);
  s.expect_size("forward_dynamics", "qd", qd);
  s.expect_size("forward_dynamics", "tau", tau);
  VectorXd qdd(s.n);
  s.accel(q, qd, tau, qdd);
  return qdd;
}

VectorXd RobotArm::inverse_dynamics(const VectorXd& q, const VectorXd& qd, const VectorXd& qdd) {
  Impl& s = *impl_;
  s.expect_size("inverse_dynamics", "q", q);
  s.expect_size("inverse_dynamics", "qd", qd);
  s.expect_size("inverse_dynamics", "qdd", qdd);
  VectorXd tau = pinocchio::rnea(*s.model, s.data, CRef(q), CRef(qd), CRef(qdd));
  VectorXd f(s.n);
  friction_into(s.config, qd, f);
  return tau + f;
}

MatrixXd RobotArm::mass_matrix(const VectorXd& q) {
  Impl& s = *impl_;
  s.expect_size("mass_matrix", "q", q);
  pinocchio::crba(*s.model, s.data, CRef(q), pinocchio::Convention::WORLD);
  MatrixXd M = s.data.M;  // CRBA fills the upper triangle
  M.triangularView<Eigen::StrictlyLower>() = s.data.M.transpose();
  return M;
}

VectorXd RobotArm::gravity(const VectorXd& q) {
  Impl& s = *impl_;
  s.expect_size("gravity", "q", q);
  return pinocchio::computeGeneralizedGravity(*s.model, s.data, CRef(q));
}

VectorXd RobotArm::coriolis_times_qd(const VectorXd& q, const VectorXd& qd) {
  Impl& s = *impl_;
  s.expect_size("coriolis_times_qd", "q", q);
  s.expect_size("coriolis_times_qd", "qd", qd);
  VectorXd nle = pinocchio::nonLinearEffects(*s.model, s.data, CRef(q), CRef(qd));  // C q' + G
  return nle - pinocchio::computeGeneralizedGravity(*s.model, s.data, CRef(q));
}

void RobotArm::accel_into(const VectorXd& q, const VectorXd& qd, const VectorXd& tau,
                          VectorXd& qdd) noexcept {
  impl_->accel(q, qd, tau, qdd);
}

}  // namespace neurocore
