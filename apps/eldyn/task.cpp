// eldyn task MODEL [--frame F] --q ... --qd ... [--rows all|position|orientation]
// [--reference local-world-aligned|local|world] [--damping L] [--json]: the task space of one
// frame at one state (task_space.hpp, docs/interaction.md): Lambda, mu, the task gravity
// Jbar^T g, Jbar, the null-space projector and the smallest singular value of J M^-1/2.
#include <eldyn/eldyn.hpp>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>

#include "common.hpp"

namespace eldyn::cli {
namespace {

struct TaskOptions {
  ModelOptions model;
  std::string frame, q, qd, rows = "all", reference = "local-world-aligned";
  double damping = 0;
  CLI::Option *q_opt = nullptr, *qd_opt = nullptr;
  bool json = false;
};

const std::map<std::string, ReferenceFrame> kReferences = {
    {"local-world-aligned", ReferenceFrame::local_world_aligned},
    {"local", ReferenceFrame::local},
    {"world", ReferenceFrame::world}};

// the labels of the task's rows: v_x ... w_z, or three of them
std::vector<std::string> row_labels(TaskRows rows) {
  const std::vector<std::string> all = {"v_x", "v_y", "v_z", "w_x", "w_y", "w_z"};
  if (rows == TaskRows::all) return all;
  const auto first = all.begin() + (rows == TaskRows::orientation ? 3 : 0);
  return {first, first + 3};
}

// "[v; w] of the frame's origin, root axes" and its kin, as frame_jacobian says
std::string meaning(const Model& model, ReferenceFrame rf) {
  if (rf == ReferenceFrame::local) return "the frame's origin, in the frame's own axes";
  if (rf == ReferenceFrame::world)
    return "the point at the root origin moving with the frame, axes of " + model.root_name();
  return "the frame's origin, in the axes of the root frame " + model.root_name();
}

std::string json_report(const Model& model, const TaskOptions& o, const TaskFrame& task,
                        const Data& d, const Eigen::VectorXd& q, const Eigen::VectorXd& qd) {
  nlohmann::ordered_json j;
  j["frame"] = model.frames()[static_cast<size_t>(task.frame)].name;
  j["rows"] = row_labels(task.rows);
  j["reference"] = o.reference;
  j["damping"] = task.damping;
  j["joints"] = model.joint_names();
  j["q"] = json_list(q), j["qd"] = json_list(qd);
  j["Lambda"] = json_rows(d.Lambda), j["Lambda_inv"] = json_rows(d.Lambda_inv);
  j["mu"] = json_rows(d.mu), j["mu_qd"] = json_list(d.mu_qd);
  j["gravity"] = json_list(d.task_gravity), j["Jbar"] = json_rows(d.Jbar);
  j["N"] = json_rows(d.N), j["J"] = json_rows(d.task_J), j["Jdot"] = json_rows(d.task_Jdot);
  j["smallest_singular_value"] = d.smallest_singular_value;
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

std::string text_report(const Model& model, const TaskFrame& task, const Data& d) {
  const auto x = row_labels(task.rows);
  const auto joints = model.joint_names();
  std::ostringstream os;
  os << "model " << model.name() << " (n = " << model.n() << "), task space of frame "
     << model.frames()[static_cast<size_t>(task.frame)].name << ": rows [" << to_string(task.rows)
     << "] of [v; w] at " << meaning(model, task.reference) << "\n"
     << "smallest singular value of J M^-1/2: " << fmt(d.smallest_singular_value)
     << (task.damping > 0 ? ", damping " + fmt(task.damping) +
                                " (Lambda = (J M^-1 J^T + "
                                "damping^2 1)^-1)"
                          : "")
     << "\n\nLambda = (J M^-1 J^T)^-1 (kg, kg m, kg m^2):\n"
     << format_matrix(d.Lambda, x, x) << "\n"
     << "mu = (Jbar^T C - Lambda Jdot) Jbar:\n"
     << format_matrix(d.mu, x, x) << "\n"
     << "task Coriolis force mu_qd = (Jbar^T C - Lambda Jdot) qd and gravity Jbar^T g:\n"
     << format_matrix((Eigen::MatrixXd(d.mu_qd.size(), 2) << d.mu_qd, d.task_gravity).finished(), x,
                      {"mu_qd", "gravity"})
     << "\n"
     << "Jbar = M^-1 J^T Lambda (rows: joints):\n"
     << format_matrix(d.Jbar, joints, x) << "\n"
     << "N = 1 - Jbar J (null-space projector; of torques: N^T):\n"
     << format_matrix(d.N, joints, index_labels(model.n()));
  return os.str();
}

// the task and the state of the options, the frame by name or the first tip
void run_task(const TaskOptions& o) {
  const Model model = load(o.model);
  TaskFrame task;
  task.frame =
      o.frame.empty() ? tip_frames(model).at(0) : frame_named(model, o.model.path, o.frame);
  task.rows = task_rows_from_string(o.rows);
  task.reference = kReferences.at(o.reference);
  task.damping = o.damping;
  const Eigen::VectorXd q = parse_vector("--q", o.q, model.n(), o.q_opt->count() == 0);
  const Eigen::VectorXd qd = parse_vector("--qd", o.qd, model.n(), o.qd_opt->count() == 0);
  if (!(o.damping >= 0))
    throw std::invalid_argument("--damping: must be >= 0, got " + fmt(o.damping));
  Data data(model);
  try {
    task_space_dynamics(model, data, q, qd, task);
  } catch (const NumericalError& e) {
    throw NumericalError(std::string(e.what()) + " (--damping)");
  }
  require_finite("Lambda", data.Lambda);
  require_finite("mu", data.mu);
  require_finite("Jbar", data.Jbar);
  std::cout << (o.json ? json_report(model, o, task, data, q, qd) : text_report(model, task, data));
}

}  // namespace

void add_task(CLI::App& app, int& status) {
  auto o = std::make_shared<TaskOptions>();
  CLI::App* sub = app.add_subcommand(
      "task", "the task space of a frame at one state: Lambda, mu, Jbar^T g, Jbar, N");
  add_model_options(*sub, o->model);
  sub->add_option("--frame", o->frame, "the task's frame (default: the first tip frame)")
      ->type_name("NAME");
  o->q_opt =
      sub->add_option("--q", o->q, "joint positions, rad or m (default 0)")->type_name("V1,V2,...");
  o->qd_opt =
      sub->add_option("--qd", o->qd, "joint velocities (default 0)")->type_name("V1,V2,...");
  sub->add_option("--rows", o->rows, "the task's rows of [v; w]: all, position or orientation")
      ->check(CLI::IsMember({"all", "position", "orientation"}));
  sub->add_option("--reference", o->reference,
                  "where v is taken and in which axes: local-world-aligned (the frame's origin, "
                  "root axes: the default), local (the frame's axes) or world (the root origin)")
      ->check(CLI::IsMember({"local-world-aligned", "local", "world"}));
  sub->add_option("--damping", o->damping,
                  "lambda >= 0: Lambda = (J M^-1 J^T + lambda^2 1)^-1, bounded at singularities");
  sub->add_flag("--json", o->json, "print JSON instead of text");
  sub->callback([o, &status] {
    run_task(*o);
    status = 0;
  });
}

}  // namespace eldyn::cli
