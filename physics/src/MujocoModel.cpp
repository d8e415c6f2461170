#include "cgrasp/physics/MujocoModel.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "cgrasp/common/InputError.h"
#include "cgrasp/kinematics/PlanarPrimitives.h"
#include "cgrasp/validity/ConvexDecomposition.h"

namespace cgrasp {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kGravity = 9.81;
constexpr double kStageMass = 1.0;  // kg: the stage's own moving mass

std::string linkName(int k) {
  return "link" + std::to_string(k);
}
std::string chordName(int k) {
  return "chord" + std::to_string(k);
}
std::string hingeName(int k) {
  return "hinge" + std::to_string(k);
}
std::string objectName(size_t i) {
  return "object" + std::to_string(i);
}

/// A servo's joint attributes: armature and damping that give stiffness kp the natural
/// period T, critically damped, whatever kp is.
std::string servoJoint(double kp, const PhysicsOptions& o) {
  std::ostringstream os;
  const double w = 2.0 * kPi / o.servo_period;
  os << " armature=\"" << kp / (w * w) << "\" damping=\"" << 2.0 * kp / w << "\"";
  return os.str();
}

std::string servoActuator(const std::string& joint, double kp, double tau, double bias = 0.0) {
  std::ostringstream os;
  os << "    <general name=\"a_" << joint << "\" joint=\"" << joint
     << "\" dyntype=\"filter\" dynprm=\"" << tau << "\" gaintype=\"fixed\" gainprm=\"" << kp
     << "\" biastype=\"affine\" biasprm=\"" << bias << " " << -kp << " 0\"/>\n";
  return os.str();
}

void objectXml(std::ostringstream& body, std::ostringstream& assets, const SceneObject& o,
               size_t index, const PhysicsOptions& options) {
  const std::string name = objectName(index);
  // condim 4 adds torsional friction (the 5 mm below: the radius of a soft tube's contact
  // patch). With point contacts only, a wrap that touches a polygon at a few vertices let
  // it pivot about a horizontal axis through them and tip out during the lift
  // (docs/PHYSICS.md).
  const std::string contact =
      "\" contype=\"1\" conaffinity=\"3\" condim=\"4\" priority=\"1\" solref=\"" +
      std::to_string(options.contact_time_constant) + " 1\"";
  std::ostringstream friction;
  friction << " friction=\"" << o.friction << " 0.005 0.0001\"";
  const double half_h = 0.5 * o.height;
  if (o.kind == SceneObject::Kind::Circle) {
    body << "    <body name=\"" << name << "\" pos=\"" << o.center.x() << " " << -o.center.y()
         << " " << half_h << "\">\n      <freejoint/>\n"
         << "      <geom name=\"" << name << "_0\" type=\"cylinder\" size=\"" << o.radius << " "
         << half_h << "\" mass=\"" << o.mass << contact << friction.str() << "/>\n    </body>\n";
    return;
  }
  if (o.kind == SceneObject::Kind::Box) {
    body << "    <body name=\"" << name << "\" pos=\"" << o.center.x() << " " << -o.center.y()
         << " " << half_h << "\" quat=\"" << std::cos(0.5 * o.yaw) << " 0 0 "
         << std::sin(0.5 * o.yaw) << "\">\n      <freejoint/>\n"
         << "      <geom name=\"" << name << "_0\" type=\"box\" size=\"" << 0.5 * o.size.x() << " "
         << 0.5 * o.size.y() << " " << half_h << "\" mass=\"" << o.mass << contact << friction.str()
         << "/>\n    </body>\n";
    return;
  }
  // A polygon: its convex parts as prism meshes (MuJoCo collides convex hulls only).
  const std::vector<Eigen::Vector2d> outline = o.outline();
  const Eigen::Vector2d c = areaCentroid(outline);
  const double area = signedArea(outline);
  body << "    <body name=\"" << name << "\" pos=\"" << c.x() << " " << -c.y() << " " << half_h
       << "\">\n      <freejoint/>\n";
  const auto parts = convexDecomposition(outline);
  for (size_t p = 0; p < parts.size(); ++p) {
    const std::string mesh = name + "_" + std::to_string(p);
    assets << "    <mesh name=\"" << mesh << "\" vertex=\"";
    for (double z : {-half_h, half_h}) {
      for (const auto& v : parts[p])
        assets << v.x() - c.x() << " " << -(v.y() - c.y()) << " " << z << " ";
    }
    assets << "\"/>\n";
    body << "      <geom name=\"" << mesh << "\" type=\"mesh\" mesh=\"" << mesh << "\" mass=\""
         << o.mass * signedArea(parts[p]) / area << contact << friction.str() << "/>\n";
  }
  body << "    </body>\n";
}

}  // namespace

void validatePhysicsOptions(const PhysicsOptions& o) {
  auto positive = [](double v, const char* key) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      std::ostringstream os;
      os << key << ": must be a positive number, got " << v;
      throw InputError(os.str());
    }
  };
  if (o.links_per_section < 2 || o.links_per_section > 60) {
    throw InputError("links per section: expected 2 to 60, got " +
                     std::to_string(o.links_per_section));
  }
  positive(o.timestep, "timestep");
  positive(o.axial_stiffness, "axial stiffness");
  positive(o.servo_period, "servo period");
  positive(o.lift_stiffness, "lift stiffness");
  positive(o.impratio, "impratio");
  if (!(o.arm_friction >= 0.0)) throw InputError("arm friction: must not be negative");
  if (o.noslip_iterations < 0) throw InputError("noslip iterations: must not be negative");
  if (o.servo_period < 4.0 * o.timestep) {
    throw InputError("servo period: must be at least 4 time steps for a stable servo");
  }
  positive(o.contact_time_constant, "contact time constant");
  if (o.contact_time_constant < 2.0 * o.timestep) {
    throw InputError("contact time constant: must be at least 2 time steps");
  }
}

std::string mujocoSceneXml(const Scene& scene, const std::vector<double>& link_lengths,
                           const PhysicsOptions& o) {
  validatePhysicsOptions(o);
  const Arm& arm = scene.arm;
  const int n = o.links_per_section;
  if (link_lengths.size() != static_cast<size_t>(arm.sectionCount())) {
    throw InputError("physics: expected one link length per section");
  }
  double arm_mass = kStageMass;
  for (const auto& sec : arm.sections()) arm_mass += sec.mass;

  std::ostringstream xml, assets, objects, actuators, tree;
  const double tau_min = 2.0 * o.timestep;  // a filter faster than this is unstable
  tree << "    <body name=\"stage\">\n"
       << "      <joint name=\"lift\" type=\"slide\" axis=\"0 0 1\""
       << servoJoint(o.lift_stiffness, o) << "/>\n"
       << "      <inertial pos=\"0 0 0\" mass=\"" << kStageMass
       << "\" diaginertia=\"0.01 0.01 0.01\"/>\n";
  actuators << servoActuator("lift", o.lift_stiffness, tau_min, arm_mass * kGravity);
  const int links = arm.sectionCount() * n;
  for (int k = 0; k < links; ++k) {
    const int i = k / n;
    const SectionSpec& sec = arm.section(i);
    const double link_length = link_lengths[static_cast<size_t>(i)];
    const double tau = std::max(sec.time_constant, tau_min);
    const double kp_hinge = sec.bending_stiffness / link_length;
    const double kp_slide = o.axial_stiffness / link_length;
    const std::string indent(static_cast<size_t>(6 + 2 * k), ' ');
    tree << indent << "<body name=\"" << linkName(k) << "\">\n";
    if (k > 0) {
      tree << indent << "  <joint name=\"" << chordName(k - 1)
           << "\" type=\"slide\" axis=\"0 -1 0\"" << servoJoint(kp_slide, o) << "/>\n";
      actuators << servoActuator(chordName(k - 1), kp_slide,
                                 std::max(arm.section((k - 1) / n).time_constant, tau_min));
    }
    tree << indent << "  <joint name=\"" << hingeName(k) << "\" type=\"hinge\" axis=\"0 0 -1\""
         << servoJoint(kp_hinge, o) << "/>\n";
    actuators << servoActuator(hingeName(k), kp_hinge, tau);
    tree << indent << "  <geom name=\"" << linkName(k) << "\" type=\"capsule\" fromto=\"0 0 "
         << sec.radius << " 0 " << -link_length << " " << sec.radius << "\" size=\"" << sec.radius
         << "\" mass=\"" << sec.mass / n
         << "\" contype=\"2\" conaffinity=\"0\" condim=\"3\" friction=\"" << o.arm_friction
         << " 0.005 0.0001\"/>\n";
  }
  const std::string indent(static_cast<size_t>(6 + 2 * links), ' ');
  tree << indent << "<body name=\"tip\">\n"
       << indent << "  <joint name=\"" << chordName(links - 1)
       << "\" type=\"slide\" axis=\"0 -1 0\""
       << servoJoint(o.axial_stiffness / link_lengths.back(), o) << "/>\n"
       << indent << "  <inertial pos=\"0 0 0\" mass=\"0.001\" diaginertia=\"1e-7 1e-7 1e-7\"/>\n"
       << indent << "</body>\n";
  actuators << servoActuator(chordName(links - 1), o.axial_stiffness / link_lengths.back(),
                             std::max(arm.section(arm.sectionCount() - 1).time_constant, tau_min));
  for (int k = links - 1; k >= 0; --k) {
    tree << std::string(static_cast<size_t>(6 + 2 * k), ' ') << "</body>\n";
  }
  tree << "    </body>\n";
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    objectXml(objects, assets, scene.objects[i], i, o);
  }

  xml << "<mujoco model=\"cgrasp\">\n"
      << "  <compiler angle=\"radian\"/>\n"
      << "  <option timestep=\"" << o.timestep
      << "\" integrator=\"Euler\" cone=\"elliptic\" jacobian=\"dense\" impratio=\"" << o.impratio
      << "\" noslip_iterations=\"" << o.noslip_iterations << "\"/>\n"
      << "  <size njmax=\"1500\" nconmax=\"400\"/>\n"
      << "  <asset>\n"
      << assets.str() << "  </asset>\n"
      << "  <worldbody>\n"
      << "    <geom name=\"table\" type=\"plane\" size=\"4 4 0.1\" friction=\""
      << scene.table_friction
      << " 0.005 0.0001\" contype=\"1\" conaffinity=\"1\" condim=\"3\" priority=\"2\" solref=\""
      << o.contact_time_constant << " 1\"/>\n"
      << tree.str() << objects.str() << "  </worldbody>\n"
      << "  <actuator>\n"
      << actuators.str() << "  </actuator>\n"
      << "</mujoco>\n";
  return xml.str();
}

MujocoModel::MujocoModel(const Scene& scene, const std::vector<Configuration>& path,
                         const PhysicsOptions& options)
    : xml_(mujocoSceneXml(scene, shortestChords(path, options.links_per_section), options)),
      sections_(scene.arm.sectionCount()),
      links_(options.links_per_section) {
  // MuJoCo's default warning handler prints to stdout, where it would corrupt `simulate
  // --json`, and appends to MUJOCO_LOG.TXT in the working directory: send warnings to
  // stderr instead, once for the process.
  static const bool warnings_to_stderr = [] {
    mju_user_warning = [](const char* message) { std::fprintf(stderr, "MuJoCo: %s\n", message); };
    return true;
  }();
  (void)warnings_to_stderr;
  // mjVFS is about 2 MB: never on the stack.
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "cgrasp_scene.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(xml_.size())) != 0) {
    throw InputError("physics: MuJoCo's virtual file system refused the model");
  }
  const int slot = mj_findFileVFS(vfs.get(), file);
  std::memcpy(vfs->filedata[slot], xml_.data(), xml_.size());
  char error[1000] = "";
  model_ = mj_loadXML(file, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!model_) throw InputError(std::string("physics: MuJoCo refused the model: ") + error);
  data_ = mj_makeData(model_);

  const int links = sections_ * links_;
  auto id = [&](int type, const std::string& name) {
    const int i = mj_name2id(model_, type, name.c_str());
    if (i < 0) throw std::logic_error("physics: the generated model lacks " + name);
    return i;
  };
  for (int k = 0; k < links; ++k) {
    hinge_qpos_.push_back(model_->jnt_qposadr[id(mjOBJ_JOINT, hingeName(k))]);
    slide_qpos_.push_back(model_->jnt_qposadr[id(mjOBJ_JOINT, chordName(k))]);
    hinge_act_.push_back(id(mjOBJ_ACTUATOR, "a_" + hingeName(k)));
    slide_act_.push_back(id(mjOBJ_ACTUATOR, "a_" + chordName(k)));
    link_body_.push_back(id(mjOBJ_BODY, linkName(k)));
  }
  link_body_.push_back(id(mjOBJ_BODY, "tip"));
  lift_qpos_ = model_->jnt_qposadr[id(mjOBJ_JOINT, "lift")];
  lift_act_ = id(mjOBJ_ACTUATOR, "a_lift");
  for (size_t i = 0; i < scene.objects.size(); ++i) {
    object_body_.push_back(id(mjOBJ_BODY, objectName(i)));
  }
  geom_section_.assign(static_cast<size_t>(model_->ngeom), -1);
  geom_object_.assign(static_cast<size_t>(model_->ngeom), -1);
  for (int g = 0; g < model_->ngeom; ++g) {
    const int body = model_->geom_bodyid[g];
    for (int k = 0; k < links; ++k) {
      if (link_body_[static_cast<size_t>(k)] == body)
        geom_section_[static_cast<size_t>(g)] = k / links_;
    }
    for (size_t i = 0; i < object_body_.size(); ++i) {
      if (object_body_[i] == body) geom_object_[static_cast<size_t>(g)] = static_cast<int>(i);
    }
  }

  // At rest at `start`: joints, filter states and setpoints all agree.
  const LinkChainPose chain = linkChainPose(path.front(), links_);
  for (int k = 0; k < links; ++k) {
    const auto u = static_cast<size_t>(k);
    data_->qpos[hinge_qpos_[u]] = chain.hinge[u];
    data_->qpos[slide_qpos_[u]] = chain.chord[u];
    data_->act[hinge_act_[u]] = data_->ctrl[hinge_act_[u]] = chain.hinge[u];
    data_->act[slide_act_[u]] = data_->ctrl[slide_act_[u]] = chain.chord[u];
  }
  mj_forward(model_, data_);
}

MujocoModel::~MujocoModel() {
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

double MujocoModel::timestep() const {
  return model_->opt.timestep;
}
double MujocoModel::time() const {
  return data_->time;
}
void MujocoModel::step() {
  mj_step(model_, data_);
}

void MujocoModel::setArmTarget(const Configuration& q) {
  const LinkChainPose chain = linkChainPose(q, links_);
  for (size_t k = 0; k < chain.hinge.size(); ++k) {
    data_->ctrl[hinge_act_[k]] = chain.hinge[k];
    data_->ctrl[slide_act_[k]] = chain.chord[k];
  }
}

LinkChainPose MujocoModel::armChain() const {
  LinkChainPose chain;
  for (size_t k = 0; k < hinge_qpos_.size(); ++k) {
    chain.hinge.push_back(data_->qpos[hinge_qpos_[k]]);
    chain.chord.push_back(data_->qpos[slide_qpos_[k]]);
  }
  return chain;
}

Configuration MujocoModel::armConfiguration() const {
  return configurationOfChain(armChain(), sections_, links_);
}

void MujocoModel::setLiftTarget(double height) {
  data_->ctrl[lift_act_] = height;
}
double MujocoModel::liftHeight() const {
  return data_->qpos[lift_qpos_];
}

std::vector<Eigen::Vector3d> MujocoModel::armVertices() const {
  std::vector<Eigen::Vector3d> out;
  for (int body : link_body_) out.push_back(sceneFromMujoco(data_->xpos + 3 * body));
  return out;
}

int MujocoModel::sectionOfGeom(int geom) const {
  return geom >= 0 && geom < model_->ngeom ? geom_section_[static_cast<size_t>(geom)] : -1;
}

int MujocoModel::objectOfGeom(int geom) const {
  return geom >= 0 && geom < model_->ngeom ? geom_object_[static_cast<size_t>(geom)] : -1;
}

namespace {
Eigen::Matrix3d sceneRotation(const double* xmat) {
  // Rows of MuJoCo's frame map to the scene's (x, y, z) = (X, Z, -Y).
  Eigen::Matrix3d m;
  for (int c = 0; c < 3; ++c) {
    m(0, c) = xmat[0 + c];
    m(1, c) = xmat[6 + c];
    m(2, c) = -xmat[3 + c];
  }
  return m;
}
}  // namespace

Eigen::Vector3d MujocoModel::objectPosition(int object) const {
  return sceneFromMujoco(data_->xipos + 3 * object_body_[static_cast<size_t>(object)]);
}

Eigen::Matrix3d MujocoModel::objectRotation(int object) const {
  // The body frame, not the inertial one: its z axis is the object's up at the start.
  return sceneRotation(data_->xmat + 9 * object_body_[static_cast<size_t>(object)]);
}

Eigen::Vector3d MujocoModel::linkPosition(int link) const {
  return sceneFromMujoco(data_->xpos + 3 * link_body_[static_cast<size_t>(link)]);
}

Eigen::Matrix3d MujocoModel::linkRotation(int link) const {
  return sceneRotation(data_->xmat + 9 * link_body_[static_cast<size_t>(link)]);
}

}  // namespace cgrasp
