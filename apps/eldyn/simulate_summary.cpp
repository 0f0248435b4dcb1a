// eldyn simulate: the summary of a run (simulate.hpp), as text or JSON: the plan, what the run
// did, the tracking error, the energy's drift and power balance, the Lyapunov function, the
// saturated torques and limit hits, and PD + gravity's steady-state error against its
// prediction (control::pd_gravity_offset).
#include <cmath>
#include <eldyn/control/pd_gravity.hpp>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "simulate.hpp"

namespace eldyn::cli {
namespace {

// "panda_joint3 12, panda_joint5 40" for the non-zero counts, "none" when all are zero
std::string nonzero_counts(const std::vector<long>& counts, const std::vector<std::string>& names,
                           const std::string& of) {
  std::string s;
  for (size_t i = 0; i < counts.size(); ++i)
    if (counts[i] > 0) s += (s.empty() ? "" : ", ") + names[i] + " " + std::to_string(counts[i]);
  return s.empty() ? "none" : s + of;
}

nlohmann::ordered_json nonzero_json(const std::vector<long>& counts,
                                    const std::vector<std::string>& names) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (size_t i = 0; i < counts.size(); ++i)
    if (counts[i] > 0) j[names[i]] = counts[i];
  return j;
}

nlohmann::ordered_json vec_json(const Eigen::VectorXd& v) {
  return std::vector<double>(v.begin(), v.end());
}

// a rate as a whole number with thousands separators: "71,803"
std::string grouped(double x) {
  const std::string digits = std::to_string(static_cast<long long>(std::llround(x)));
  std::string out;
  for (size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ",";
    out += digits[i];
  }
  return out;
}

// a vector in 6 digits: "[1, 2, 3]", or one number when all entries are equal
std::string vec_text(const Eigen::VectorXd& v) {
  if (v.size() && (v.array() == v[0]).all()) return fmt(v[0], 6) + " (every joint)";
  std::string s = "[";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt(v[i], 6);
  return s + "]";
}

// "rad", or "rad or m" when some joint is prismatic
std::string position_unit(const Model& model) {
  for (int i = 0; i < model.n(); ++i)
    if (model.coordinate_joint(i).joint_type == JointType::prismatic) return "rad or m";
  return "rad";
}

// the rows of the plan: model, controller and its gains, trajectory, integrator
void add_plan_rows(Table& t, const Plan& p, const Model& model) {
  const bool controlled = p.controller != "none";
  t.add_row({"model", model.name() + " (n = " + std::to_string(model.n()) + ")"});
  t.add_row({"controller", controlled ? p.controller : "none (tau = 0)"});
  if (p.controller == "slotine-li")
    t.add_row({"", "lambda " + vec_text(p.lambda) + " 1/s, kd " + vec_text(p.kd) + " N m s/rad, " +
                       "C: " + lagrange::to_string(p.factorization)});
  else if (p.controller == "adaptive-slotine-li")
    t.add_row({"", "lambda " + vec_text(p.lambda) + " 1/s, kd " + vec_text(p.kd) +
                       " N m s/rad, gamma " + fmt(p.gamma, 6)});
  else if (p.controller == "computed-torque")
    t.add_row({"", "kp " + vec_text(p.kp) + " 1/s^2, kd " + vec_text(p.kd) + " 1/s"});
  else if (p.task)
    t.add_row({"", task_gains_text(p)});
  else if (controlled)
    t.add_row({"", "kp " + vec_text(p.kp) + " N m/rad, kd " + vec_text(p.kd) + " N m s/rad"});
  if (controlled && p.model_error > 0)
    t.add_row({"", "controller's model: parameters off by up to " + fmt(p.model_error, 6) +
                       " % (seed " + std::to_string(p.seed) + ")"});
  t.add_row({"trajectory", p.trajectory == "quintic" || p.trajectory == "line"
                               ? p.trajectory + ", " + fmt(p.tf, 6) + " s"
                           : p.trajectory == "file" ? "file " + p.trajectory_file
                                                    : p.trajectory});
  t.add_row(
      {"integrator", std::string(simulation::to_string(p.sim.integrator)) +
                         (p.sim.integrator == simulation::Integrator::rk45
                              ? ", rtol " + fmt(p.sim.rtol, 3) + ", atol " + fmt(p.sim.atol, 3) +
                                    ", samples every " + fmt(p.sim.dt, 6) + " s"
                              : ", dt = " + fmt(p.sim.dt, 6) + " s")});
}

// the rows of the run: steps, wall time, tracking error
void add_run_rows(Table& t, const Plan& p, const Model& model, const Result& r) {
  const auto names = model.joint_names();
  const Stats& st = r.stats;
  const simulation::Report& rep = r.report;
  const std::string unit = position_unit(model);
  t.add_row({"run", "t = 0 ... " + fmt(rep.t_end, 10) + " s of " + fmt(p.sim.duration, 10) +
                        " s: " + std::to_string(rep.steps) + " steps" +
                        (p.sim.integrator == simulation::Integrator::rk45
                             ? " (" + std::to_string(rep.rejected_steps) + " rejected)"
                             : "") +
                        ", " + std::to_string(rep.evaluations) + " evaluations, " +
                        std::to_string(rep.samples) + " samples"});
  t.add_row({"wall time", fmt(r.wall, 3) + " s (" +
                              grouped(r.wall > 0 ? static_cast<double>(rep.steps) / r.wall : 0) +
                              " steps/s)"});
  if (p.trajectory == "none" || p.task) return;  // a task's errors: add_interaction_rows
  t.add_row({"tracking", "max|q - q_des| at t = " + fmt(st.t_end, 10) +
                             " s: " + fmt(st.err_end, 3) + " " + unit + " (" +
                             names[static_cast<size_t>(st.err_end_joint)] + ")"});
  t.add_row({"", "over the run: " + fmt(st.err_max, 3) + " " + unit + " (" +
                     names[static_cast<size_t>(st.err_max_joint)] +
                     " at t = " + fmt(st.err_max_t, 6) + " s)"});
}

// the rows of the energy: drift, power balance, the Lyapunov function
void add_energy_rows(Table& t, const Stats& st) {
  const double S = st.scale();
  t.add_row({"energy", "E(0) = " + fmt(st.E0, 10) + " J, E(T) = " + fmt(st.E_end, 10) +
                           " J; drift max|E(t) - E(0)| / S = " + fmt(st.drift / S, 3)});
  t.add_row({"", "S = max(|E(0)|, max K) = " + fmt(S, 6) + " J"});
  t.add_row({"power balance", "E(T) - E(0) = " + fmt(st.E_end - st.E0, 10) +
                                  " J, work W(T) = " + fmt(st.W_end, 10) +
                                  " J; max|E(t) - E(0) - W(t)| / S = " + fmt(st.balance / S, 3)});
  if (std::isfinite(st.V0))
    t.add_row({"lyapunov", "V(0) = " + fmt(st.V0, 6) + ", V(T) = " + fmt(st.V_end, 6) +
                               ", max V = " + fmt(st.V_max, 6) +
                               " J; largest rise above its running minimum " + fmt(st.V_rise, 3) +
                               " J"});
}

// the rows of the limits and the outputs: saturation, limit hits, stop, CSV, figure
void add_limit_rows(Table& t, const Plan& p, const Model& model, const Result& r,
                    const SimulateOptions& o) {
  const auto names = model.joint_names();
  const simulation::Report& rep = r.report;
  t.add_row(
      {"saturated", nonzero_counts(rep.saturated, names,
                                   " of " + std::to_string(rep.evaluations) + " evaluations")});
  t.add_row({"limit hits", p.sim.position_limits == simulation::LimitMode::ignore
                               ? "not enforced (--limits ignore)"
                               : nonzero_counts(rep.limit_hits, names, " steps")});
  if (rep.stopped) t.add_row({"stopped", rep.message + " (--limits stop)"});
  if (!o.out.empty()) t.add_row({"csv", o.out + " (" + std::to_string(r.rows) + " rows)"});
  if (!o.plot.empty()) t.add_row({"plot", o.plot});
  if (!o.view.empty()) t.add_row({"view", o.view});
}

// PD + gravity with a wrong g^: the offset it settles at against the prediction
std::string offset_table(const Model& model, const Stats& st, const Offsets& offset) {
  const auto names = model.joint_names();
  Table e({"joint", "q - q_d at T", "Kp^-1 (g^ - g)(q_d)", "Kp^-1 (g^ - g)(q(T))"},
          {false, true, true, true});
  for (int i = 0; i < model.n(); ++i)
    e.add_row({names[static_cast<size_t>(i)], fmt(st.e_end[i], 4), fmt(offset.at_goal[i], 4),
               fmt(offset.at_end[i], 4)});
  return "\nsteady-state error of PD + gravity with the controller's g^ (" + position_unit(model) +
         "):\n" + e.str();
}

// the plan's part of the JSON summary
void plan_json(nlohmann::ordered_json& j, const Plan& p, const Model& model) {
  j["model"] = model.name();
  j["n"] = model.n();
  j["joints"] = model.joint_names();
  j["controller"] = p.controller;
  if (p.controller == "slotine-li") j["factorization"] = lagrange::to_string(p.factorization);
  if (p.kp.size()) j["kp"] = vec_json(p.kp);
  if (p.kd.size()) j["kd"] = vec_json(p.kd);
  if (p.lambda.size()) j["lambda"] = vec_json(p.lambda);
  if (p.controller == "adaptive-slotine-li") j["gamma"] = p.gamma;
  j["model_error"] = p.model_error;
  j["seed"] = p.seed;
  j["trajectory"] = p.trajectory == "file" ? "file:" + p.trajectory_file : p.trajectory;
  j["integrator"] = simulation::to_string(p.sim.integrator);
  j["dt"] = p.sim.dt;
  j["duration"] = p.sim.duration;
}

}  // namespace

void Stats::add(const simulation::Sample& s, bool lyapunov) {
  if (samples++ == 0) {
    E0 = s.energy;
    P0 = s.potential_energy;
    V0 = V_min = V_max = s.lyapunov;
    V_positive_min = std::numeric_limits<double>::infinity();
  }
  K_max = std::max(K_max, s.kinetic_energy);
  drift = std::max(drift, std::abs(s.energy - E0));
  balance = std::max(balance, std::abs(s.energy - E0 - s.work));
  E_end = s.energy;
  W_end = s.work;
  t_end = s.t;
  // the tracking error: max over joints, and its largest value over the run
  e_end = s.q - s.reference.q;
  q_end = s.q;
  Eigen::Index j = 0;
  err_end = e_end.size() ? e_end.cwiseAbs().maxCoeff(&j) : 0;
  err_end_joint = static_cast<int>(j);
  if (err_end > err_max || err_max_joint < 0) {
    err_max = err_end;
    err_max_t = s.t;
    err_max_joint = err_end_joint;
  }
  if (lyapunov) {
    // the largest rise of V above its running minimum: 0 when V never increases
    V_end = s.lyapunov;
    V_min = std::min(V_min, s.lyapunov);
    V_max = std::max(V_max, s.lyapunov);
    V_rise = std::max(V_rise, s.lyapunov - V_min);
    if (s.lyapunov > 0) V_positive_min = std::min(V_positive_min, s.lyapunov);
  }
}

double Stats::scale() const {
  const double s = std::max(std::abs(E0), K_max);
  return s > 0 ? s : 1;
}

Offsets predicted_offsets(const Plan& p, const Model& model, const Model& controller,
                          const Eigen::VectorXd& q_end) {
  if (p.controller != "pd-gravity" || p.model_error == 0 || p.qgoal.size() == 0) return {};
  // Kp^-1 (g^ - g) at the goal and at the end
  Offsets o{Eigen::VectorXd(model.n()), Eigen::VectorXd(model.n())};
  control::pd_gravity_offset(model, controller, p.kp, p.qgoal, o.at_goal);
  control::pd_gravity_offset(model, controller, p.kp, q_end, o.at_end);
  return o;
}

// the one-line description of the run (the summary's and the figure's title)
std::string describe(const Plan& p, const Model& model) {
  std::ostringstream s;
  s << model.name() << ": ";
  if (p.controller == "none")
    s << "no controller";
  else
    s << p.controller;
  if (p.controller == "slotine-li") s << " (C: " << lagrange::to_string(p.factorization) << ")";
  if (p.model_error > 0)
    s << ", model error " << fmt(p.model_error, 6) << " % (seed " << p.seed << ")";
  if (p.task)
    s << " of " << model.frames()[static_cast<size_t>(p.task_frame.frame)].name << ", "
      << (p.trajectory == "line" ? "line to x_goal in " + fmt(p.tf, 6) + " s"
          : p.trajectory == "circle"
              ? "circle of " + fmt(p.radius, 6) + " m in " + fmt(p.period, 6) + " s"
              : std::string("set point x_goal"));
  else if (p.trajectory == "quintic")
    s << ", quintic to q_goal in " << fmt(p.tf, 6) << " s";
  else if (p.trajectory == "setpoint")
    s << ", set point";
  else if (p.trajectory == "sine")
    s << ", sine about q0";
  else if (p.trajectory == "file")
    s << ", trajectory from " << p.trajectory_file;
  s << ", " << simulation::to_string(p.sim.integrator);
  if (p.sim.integrator == simulation::Integrator::rk45)
    s << " (rtol " << fmt(p.sim.rtol, 3) << ")";
  else
    s << " (dt = " << fmt(p.sim.dt, 6) << " s)";
  return s.str();
}

std::string text_summary(const Plan& p, const Model& model, const Result& r,
                         const SimulateOptions& o, const Offsets& offset) {
  Table t({"", ""});
  add_plan_rows(t, p, model);
  add_run_rows(t, p, model, r);
  add_interaction_rows(t, p, model, r.interaction);
  add_energy_rows(t, r.stats);
  add_limit_rows(t, p, model, r, o);
  // the table without its (empty) header line, under the description
  std::string s =
      "eldyn simulate: " + describe(p, model) + "\n\n" + t.str().substr(t.str().find('\n') + 1);
  if (offset.at_goal.size()) s += offset_table(model, r.stats, offset);
  return s;
}

std::string json_summary(const Plan& p, const Model& model, const Result& r,
                         const SimulateOptions& o, const Offsets& offset) {
  const auto names = model.joint_names();
  const Stats& st = r.stats;
  const simulation::Report& rep = r.report;
  const double S = st.scale();
  const bool reference = p.trajectory != "none" && !p.task;  // a task's: interaction_json
  nlohmann::ordered_json j;
  plan_json(j, p, model);
  // the run
  j["t_end"] = rep.t_end;
  j["steps"] = rep.steps;
  j["rejected_steps"] = rep.rejected_steps;
  j["evaluations"] = rep.evaluations;
  j["samples"] = rep.samples;
  j["wall_time_s"] = r.wall;
  j["steps_per_second"] = r.wall > 0 ? static_cast<double>(rep.steps) / r.wall : 0;
  j["final_tracking_error"] = reference ? nlohmann::ordered_json(st.err_end) : nullptr;
  j["max_tracking_error"] = reference ? nlohmann::ordered_json(st.err_max) : nullptr;
  j["final_error"] = reference ? vec_json(st.e_end) : nullptr;
  if (offset.at_goal.size()) {
    j["predicted_offset"] = vec_json(offset.at_goal);
    j["equilibrium_offset"] = vec_json(offset.at_end);
  }
  j["energy_initial"] = st.E0;
  j["energy_final"] = st.E_end;
  j["energy_scale"] = S;
  j["energy_drift"] = st.drift / S;
  j["work"] = st.W_end;
  j["energy_balance_error"] = st.balance / S;
  if (std::isfinite(st.V0)) {
    j["lyapunov_initial"] = st.V0;
    j["lyapunov_final"] = st.V_end;
    j["lyapunov_max"] = st.V_max;
    j["lyapunov_max_rise"] = st.V_rise;
  }
  interaction_json(j, p, model, r.interaction);
  j["saturated"] = nonzero_json(rep.saturated, names);
  j["limit_hits"] = nonzero_json(rep.limit_hits, names);
  j["stopped"] = rep.stopped;
  j["message"] = rep.message;
  j["csv"] = o.out.empty() ? nullptr : nlohmann::ordered_json(o.out);
  j["plot"] = o.plot.empty() ? nullptr : nlohmann::ordered_json(o.plot);
  j["view"] = o.view.empty() ? nullptr : nlohmann::ordered_json(o.view);
  return j.dump(2, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
}

}  // namespace eldyn::cli
