// eldyn fk MODEL [--frame NAME]... --q ...: the pose of frames in the root frame (position,
// rotation matrix, quaternion, roll-pitch-yaw); eldyn jacobian MODEL [--frame NAME]... --q ...:
// their 6 x n geometric Jacobians [v; w] (v of the frame's origin, both in the root frame's
// axes). Without --frame: the tip frames of the model (eldyn::tip_frames), the end effectors.
#include <cmath>
#include <eldyn/eldyn.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common.hpp"

namespace eldyn::cli {
namespace {

using Json = nlohmann::ordered_json;

/// The options of fk and jacobian.
struct FrameOptions {
  ModelOptions model;
  std::vector<std::string> frames;  ///< --frame NAME (repeatable); none: the tip frames
  std::string q;                    ///< --q, comma-separated; omitted: zero
  CLI::Option* q_opt = nullptr;
  bool json = false;
};

// the index of each frame asked for, or the tip frames when none is; an unknown name is an
// error naming the model file, the frame and some frames that exist
std::vector<int> chosen_frames(const Model& model, const FrameOptions& o) {
  if (o.frames.empty()) return tip_frames(model);
  std::vector<int> out;
  for (const std::string& name : o.frames) {
    out.push_back(frame_named(model, o.model.path, name));
  }
  return out;
}

// the body a frame is attached to, or the root
std::string body_of(const Model& model, const Frame& f) {
  return f.body < 0 ? model.root_name() + " (the fixed root)" : model.body(f.body).name;
}

// roll, pitch, yaw of R = Rz(yaw) Ry(pitch) Rx(roll) (URDF's rpy); at pitch = +-pi/2, roll = 0
Eigen::Vector3d rpy(const Eigen::Matrix3d& R) {
  const double pitch = std::atan2(-R(2, 0), std::hypot(R(0, 0), R(1, 0)));
  if (std::hypot(R(0, 0), R(1, 0)) < 1e-12) return {0, pitch, std::atan2(-R(0, 1), R(1, 1))};
  return {std::atan2(R(2, 1), R(2, 2)), pitch, std::atan2(R(1, 0), R(0, 0))};
}

// the unit quaternion of R with w >= 0
Eigen::Quaterniond quaternion(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond Q(R);
  Q.normalize();
  if (Q.w() < 0) Q.coeffs() *= -1;
  return Q;
}

// "x y z" of a vector, 10 digits
std::string row(const Eigen::VectorXd& v) {
  std::string s;
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? "  " : "") + fmt(v[i]);
  return s;
}

// a vector as a JSON list
Json list(const Eigen::VectorXd& v) {
  return std::vector<double>(v.data(), v.data() + v.size());
}

// a matrix as a JSON list of rows
Json rows(const Eigen::MatrixXd& m) {
  Json j = Json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) j.push_back(list(m.row(i).transpose()));
  return j;
}

// what every report starts with: the model, its root, the joints and q
Json header_json(const Model& model, const Eigen::VectorXd& q) {
  Json j;
  j["model"] = model.name(), j["root"] = model.root_name();
  j["joints"] = model.joint_names(), j["q"] = list(q);
  return j;
}

// the text header: model, root, q, and which frames
std::string header_text(const Model& model, const Eigen::VectorXd& q, const FrameOptions& o) {
  std::ostringstream os;
  os << "model " << model.name() << " (n = " << model.n() << "), root frame " << model.root_name()
     << ", q = " << row(q) << "\n"
     << (o.frames.empty() ? "frames: the tips of the model (no --frame given)\n" : "");
  return os.str();
}

// the pose of frame f at q, as text: a table, numbers right-aligned
std::string pose_text(const Model& model, const Frame& f, const Pose& X) {
  const Eigen::Matrix3d R = X.linear();
  const Eigen::Quaterniond Q = quaternion(R);
  const Eigen::Vector3d p = X.translation(), angles = rpy(R);
  Table t({"", "", "", "", ""}, {false, true, true, true, true});
  t.add_row({"position (m)", fmt(p.x()), fmt(p.y()), fmt(p.z())});
  for (int i = 0; i < 3; ++i)
    t.add_row({i ? "" : "rotation", fmt(R(i, 0)), fmt(R(i, 1)), fmt(R(i, 2))});
  t.add_row({"quaternion w x y z", fmt(Q.w()), fmt(Q.x()), fmt(Q.y()), fmt(Q.z())});
  t.add_row({"rpy (rad)", fmt(angles.x()), fmt(angles.y()), fmt(angles.z())});
  const std::string table = t.str();
  // the table without its (empty) header line
  return "\nframe " + f.name + " (on " + body_of(model, f) + ")\n" +
         table.substr(table.find('\n') + 1);
}

// the pose of frame f at q, as JSON
Json pose_json(const Model& model, const Frame& f, const Pose& X) {
  const Eigen::Matrix3d R = X.linear();
  const Eigen::Quaterniond Q = quaternion(R);
  Json j;
  j["name"] = f.name, j["body"] = f.body < 0 ? model.root_name() : model.body(f.body).name;
  j["position"] = list(X.translation()), j["rotation"] = rows(R);
  j["quaternion"] = {{"w", Q.w()}, {"x", Q.x()}, {"y", Q.y()}, {"z", Q.z()}};
  j["rpy"] = list(rpy(R));
  return j;
}

// the rows of the Jacobian
const std::vector<std::string> kJacobianRows{"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"};

// what the Jacobian's rows are, in words
std::string jacobian_meaning(const Model& model) {
  return "[v; w] = J qd: v = velocity of the frame's origin, w = angular velocity, both in the "
         "axes of the root frame " +
         model.root_name();
}

// the JSON document (names that are not valid UTF-8 are printed with U+FFFD)
std::string dump(const Json& j) {
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

// eldyn fk: every chosen frame's pose
std::string fk_report(const Model& model, const FrameOptions& o, const Eigen::VectorXd& q) {
  Data data(model);
  Json frames = Json::array();
  std::string text = header_text(model, q, o);
  for (int f : chosen_frames(model, o)) {
    const Frame& frame = model.frames()[static_cast<size_t>(f)];
    const Pose X = frame_pose(model, data, q, f);
    require_finite("the pose of frame " + frame.name, X.matrix());
    if (o.json)
      frames.push_back(pose_json(model, frame, X));
    else
      text += pose_text(model, frame, X);
  }
  if (!o.json) return text;
  Json j = header_json(model, q);
  j["frames"] = frames;
  return dump(j);
}

// eldyn jacobian: every chosen frame's 6 x n Jacobian
std::string jacobian_report(const Model& model, const FrameOptions& o, const Eigen::VectorXd& q) {
  Data data(model);
  Matrix6X J(6, model.n());
  Json frames = Json::array();
  std::string text = header_text(model, q, o) + jacobian_meaning(model) + "\n";
  for (int f : chosen_frames(model, o)) {
    const Frame& frame = model.frames()[static_cast<size_t>(f)];
    frame_jacobian(model, data, q, f, J);
    require_finite("the Jacobian of frame " + frame.name, J);
    if (o.json) {
      frames.push_back({{"name", frame.name},
                        {"body", frame.body < 0 ? model.root_name() : model.body(frame.body).name},
                        {"jacobian", rows(J)}});
    } else {
      text += "\nframe " + frame.name + " (on " + body_of(model, frame) + "), J (6 x " +
              std::to_string(model.n()) + "), columns = joints:\n" +
              format_matrix(J, kJacobianRows, model.joint_names());
    }
  }
  if (!o.json) return text;
  Json j = header_json(model, q);
  j["rows"] = kJacobianRows;
  j["reference"] = jacobian_meaning(model);
  j["frames"] = frames;
  return dump(j);
}

// registers the options fk and jacobian share
std::shared_ptr<FrameOptions> add_frame_options(CLI::App& sub) {
  auto o = std::make_shared<FrameOptions>();
  add_model_options(sub, o->model);
  sub.add_option("--frame", o->frames,
                 "a frame (URDF link, DH frame, tool) of the model, repeatable; default: the tip "
                 "frames, the end effectors (the frames of the bodies no other body hangs from)")
      ->type_name("NAME")
      ->allow_extra_args(false);
  o->q_opt =
      sub.add_option("--q", o->q, "joint positions, rad or m (default 0)")->type_name("V1,V2,...");
  sub.add_flag("--json", o->json, "print JSON instead of text");
  return o;
}

// the model and q of a run
std::pair<Model, Eigen::VectorXd> model_and_q(const FrameOptions& o) {
  Model model = load(o.model);
  Eigen::VectorXd q = parse_vector("--q", o.q, model.n(), o.q_opt->count() == 0);
  return {std::move(model), std::move(q)};
}

}  // namespace

void add_fk(CLI::App& app, int& status) {
  CLI::App* sub = app.add_subcommand(
      "fk", "pose of frames in the root frame: position, rotation, quaternion, rpy");
  const auto o = add_frame_options(*sub);
  sub->callback([o, &status] {
    const auto [model, q] = model_and_q(*o);
    std::cout << fk_report(model, *o, q);
    status = 0;
  });
}

void add_jacobian(CLI::App& app, int& status) {
  CLI::App* sub = app.add_subcommand(
      "jacobian", "6 x n geometric Jacobian [v; w] of frames (frame origin, root frame's axes)");
  const auto o = add_frame_options(*sub);
  sub->callback([o, &status] {
    const auto [model, q] = model_and_q(*o);
    std::cout << jacobian_report(model, *o, q);
    status = 0;
  });
}

}  // namespace eldyn::cli
