// eldyn.batch: the per-state algorithms on (N, n) arrays of states, the GIL released, the
// states spread over a pool of threads (default: every core), each thread with its own Data.
// Every state is computed exactly as a single call computes it, whichever thread takes it: the
// results are the same bits for any number of threads.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>

#include "common.hpp"

namespace eldyn::python {

namespace {

// A pool of worker threads that runs one function on k participants (the caller among them).
class Pool {
 public:
  static Pool& instance() {
    static Pool* pool = new Pool();  // never destroyed: workers may outlive the interpreter's exit
    return *pool;
  }

  // runs participant(p) for p = 0 .. k-1, p = 0 on the calling thread, and waits for all
  void run(int k, const std::function<void(int)>& participant) {
    ensure_workers(k - 1);
    std::mutex done_mutex;
    std::condition_variable done_cv;
    int left = k - 1;
    {
      std::lock_guard lock(mutex_);
      for (int p = 1; p < k; ++p) {
        tasks_.emplace_back([&, p] {
          participant(p);
          std::lock_guard l(done_mutex);
          if (--left == 0) done_cv.notify_one();
        });
      }
    }
    cv_.notify_all();
    participant(0);
    std::unique_lock lock(done_mutex);
    done_cv.wait(lock, [&] { return left == 0; });
  }

  int default_threads() const { return default_threads_; }
  void set_default_threads(int k) { default_threads_ = k; }

 private:
  Pool() : default_threads_(std::max(1u, std::thread::hardware_concurrency())), pid_(getpid()) {}

  // at least `count` workers; in a child made by fork (multiprocessing), which has none of its
  // parent's threads, the pool starts again
  void ensure_workers(int count) {
    if (getpid() != pid_) {
      new (&mutex_) std::mutex();
      new (&cv_) std::condition_variable();
      tasks_.clear();
      for (std::thread& w : workers_) w = std::thread();  // detached: nothing to join
      workers_.clear();
      pid_ = getpid();
    }
    std::lock_guard lock(mutex_);
    while (static_cast<int>(workers_.size()) < count) {
      workers_.emplace_back([this] { work(); });
      workers_.back().detach();
    }
  }

  // a worker: runs tasks as they come
  void work() {
    for (;;) {
      std::function<void()> task;
      {
        std::unique_lock lock(mutex_);
        cv_.wait(lock, [&] { return !tasks_.empty(); });
        task = std::move(tasks_.front());
        tasks_.pop_front();
      }
      task();
    }
  }

  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::thread> workers_;
  std::atomic<int> default_threads_;
  pid_t pid_;  // the process the workers belong to
};

// the number of threads of a call: `threads`, or the default; ArgumentError unless >= 1
int thread_count(const py::object& threads) {
  if (threads.is_none()) return Pool::instance().default_threads();
  const int k = threads.cast<int>();
  if (k < 1) throw ArgumentError("threads: expected at least 1, got " + std::to_string(k));
  return k;
}

// the first failing state of a batch, rethrown with its index: "states[12]: q[3] is not ..."
[[noreturn]] void rethrow_state(long index, const std::exception_ptr& e) {
  const std::string where = "states[" + std::to_string(index) + "]: ";
  try {
    std::rethrow_exception(e);
  } catch (const ArgumentError& x) {
    throw ArgumentError(where + x.what());
  } catch (const NumericalError& x) {
    throw NumericalError(where + x.what());
  } catch (const ResourceError& x) {
    throw ResourceError(where + x.what());
  }
}

constexpr long kChunk = 64;  // states a thread takes at a time

// the result array: a new one, or the caller's `out` (a writable C-contiguous float64 array of
// exactly that shape: reused, no allocation and no fresh pages to fault in)
py::array_t<double> result_array(const py::object& out, const std::vector<py::ssize_t>& shape) {
  if (out.is_none()) return py::array_t<double>(shape);
  std::string want = "out: expected a writable C-contiguous float64 array of shape (";
  for (size_t i = 0; i < shape.size(); ++i) want += (i ? ", " : "") + std::to_string(shape[i]);
  want += shape.size() == 1 ? ",)" : ")";
  using Out = py::array_t<double, py::array::c_style>;
  if (!Out::check_(out)) throw ArgumentError(want);
  Out a = py::reinterpret_borrow<Out>(out);
  if (!a.writeable()) throw ArgumentError(want + ", got a read-only array");
  if (a.ndim() != static_cast<py::ssize_t>(shape.size()) ||
      !std::equal(shape.begin(), shape.end(), a.shape()))
    throw ArgumentError(want + ", got shape " + shape_string(a));
  return a;
}

// compute(model, data, rows, out) on every state i: rows[k] = input k's row i (n values), out =
// the result's row i (`size` values); inputs (N, n), result (N, *tail)
template <size_t K, typename Compute>
py::array_t<double> run_batch(PyModel& p, const std::array<const char*, K>& names,
                              const std::array<py::object, K>& objs,
                              const std::vector<py::ssize_t>& tail, const py::object& threads,
                              const py::object& out_arg, Compute compute) {
  const long n = p.model.n();
  std::array<Array, K> in;
  long N = -1;
  for (size_t k = 0; k < K; ++k) {
    in[k] = to_array(names[k], objs[k]);
    if (in[k].ndim() != 2 || in[k].shape(1) != n || (N >= 0 && in[k].shape(0) != N)) {
      const std::string rows = N >= 0 ? std::to_string(N) : "N";
      throw ArgumentError(std::string(names[k]) + ": expected shape (" + rows + ", " +
                          std::to_string(n) + "), got " + shape_string(in[k]));
    }
    N = in[k].shape(0);
  }
  std::vector<py::ssize_t> shape{N};
  shape.insert(shape.end(), tail.begin(), tail.end());
  py::array_t<double> out = result_array(out_arg, shape);
  long size = 1;
  for (py::ssize_t t : tail) size *= t;
  std::array<const double*, K> base;
  for (size_t k = 0; k < K; ++k) base[k] = in[k].data();
  double* out_base = out.mutable_data();
  const Model& model = p.model;
  const int k_threads = static_cast<int>(
      std::min<long>(thread_count(threads), std::max(1L, (N + kChunk - 1) / kChunk)));
  std::atomic<long> next{0};
  std::mutex error_mutex;
  long error_index = N;
  std::exception_ptr error;
  {
    py::gil_scoped_release release;
    Pool::instance().run(k_threads, [&](int) {
      Data data(model);
      std::array<const double*, K> rows;
      for (long b; (b = next.fetch_add(kChunk)) < N;) {
        for (long i = b; i < std::min(N, b + kChunk); ++i) {
          for (size_t k = 0; k < K; ++k) rows[k] = base[k] + i * n;
          try {
            compute(model, data, rows, out_base + i * size);
          } catch (...) {
            std::lock_guard lock(error_mutex);
            if (i < error_index) error_index = i, error = std::current_exception();
          }
        }
      }
    });
  }
  if (error) rethrow_state(error_index, error);
  return out;
}

using Rows1 = std::array<const double*, 1>;
using Rows2 = std::array<const double*, 2>;
using Rows3 = std::array<const double*, 3>;
using CVec = Eigen::Map<const Eigen::VectorXd>;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

// an (n,) result into out
void put(const Eigen::VectorXd& v, double* out) {
  std::copy(v.data(), v.data() + v.size(), out);
}
// a (rows, cols) result into out, row-major
template <typename Derived>
void put_matrix(const Eigen::MatrixBase<Derived>& m, double* out) {
  Eigen::Map<RowMajor>(out, m.rows(), m.cols()) = m;
}

const auto kThreads = py::arg("threads") = py::none();
const auto kOut = py::arg("out") = py::none();

// f(model, Q) -> (N, *tail)
template <typename Compute>
void def1(py::module_& m, const char* name, std::vector<int> tail_of_n, Compute compute,
          const char* doc) {
  m.def(
      name,
      [compute, tail_of_n](PyModel& p, const py::object& Q, const py::object& threads,
                           const py::object& out) {
        std::vector<py::ssize_t> tail;
        for (int t : tail_of_n) tail.push_back(t > 0 ? t : p.model.n());
        return run_batch<1>(
            p, {"Q"}, {Q}, tail, threads, out,
            [compute, n = p.model.n()](const Model& mo, Data& d, const Rows1& r, double* out) {
              compute(mo, d, CVec(r[0], n), out);
            });
      },
      py::arg("model"), py::arg("Q"), kThreads, kOut, doc);
}

// f(model, Q, QD) -> (N, *tail)
template <typename Compute>
void def2(py::module_& m, const char* name, std::vector<int> tail_of_n, Compute compute,
          const char* doc) {
  m.def(
      name,
      [compute, tail_of_n](PyModel& p, const py::object& Q, const py::object& QD,
                           const py::object& threads, const py::object& out) {
        std::vector<py::ssize_t> tail;
        for (int t : tail_of_n) tail.push_back(t > 0 ? t : p.model.n());
        return run_batch<2>(
            p, {"Q", "QD"}, {Q, QD}, tail, threads, out,
            [compute, n = p.model.n()](const Model& mo, Data& d, const Rows2& r, double* out) {
              compute(mo, d, CVec(r[0], n), CVec(r[1], n), out);
            });
      },
      py::arg("model"), py::arg("Q"), py::arg("QD"), kThreads, kOut, doc);
}

// f(model, Q, QD, X) -> (N, n)
template <typename Compute>
void def3(py::module_& m, const char* name, const char* x, Compute compute, const char* doc) {
  m.def(
      name,
      [compute, x](PyModel& p, const py::object& Q, const py::object& QD, const py::object& X,
                   const py::object& threads, const py::object& out) {
        return run_batch<3>(
            p, {"Q", "QD", x}, {Q, QD, X}, {p.model.n()}, threads, out,
            [compute, n = p.model.n()](const Model& mo, Data& d, const Rows3& r, double* out) {
              compute(mo, d, CVec(r[0], n), CVec(r[1], n), CVec(r[2], n), out);
            });
      },
      py::arg("model"), py::arg("Q"), py::arg("QD"), py::arg(x), kThreads, kOut, doc);
}

using Rows4 = std::array<const double*, 4>;

// f(model, Q, QD, QDD) -> (N, n, P): a regressor of each state, P = 15 nb
template <typename Compute>
void def_regressor(py::module_& m, const char* name, Compute compute, const char* doc) {
  m.def(
      name,
      [compute](PyModel& p, const py::object& Q, const py::object& QD, const py::object& QDD,
                const py::object& threads, const py::object& out) {
        const long n = p.model.n();
        return run_batch<3>(p, {"Q", "QD", "QDD"}, {Q, QD, QDD}, {n, num_parameters(p.model)},
                            threads, out,
                            [compute, n](const Model& mo, Data& d, const Rows3& r, double* out) {
                              compute(mo, d, CVec(r[0], n), CVec(r[1], n), CVec(r[2], n), out);
                            });
      },
      py::arg("model"), py::arg("Q"), py::arg("QD"), py::arg("QDD"), kThreads, kOut, doc);
}

// f(model, Q, QD, QD_R, QDD_R) -> (N, n, P): the Slotine-Li regressor of each state
template <typename Compute>
void def_reference_regressor(py::module_& m, const char* name, Compute compute, const char* doc) {
  m.def(
      name,
      [compute](PyModel& p, const py::object& Q, const py::object& QD, const py::object& QD_R,
                const py::object& QDD_R, const py::object& threads, const py::object& out) {
        const long n = p.model.n();
        return run_batch<4>(
            p, {"Q", "QD", "QD_R", "QDD_R"}, {Q, QD, QD_R, QDD_R}, {n, num_parameters(p.model)},
            threads, out, [compute, n](const Model& mo, Data& d, const Rows4& r, double* out) {
              compute(mo, d, CVec(r[0], n), CVec(r[1], n), CVec(r[2], n), CVec(r[3], n), out);
            });
      },
      py::arg("model"), py::arg("Q"), py::arg("QD"), py::arg("QD_R"), py::arg("QDD_R"), kThreads,
      kOut, doc);
}

// the pool: the default number of threads
void bind_batch_threads(py::module_& m) {
  m.def(
      "default_threads", [] { return Pool::instance().default_threads(); },
      "The number of threads a batch call uses without `threads=` (default: every core).");
  m.def(
      "set_default_threads",
      [](int k) {
        if (k < 1) throw ArgumentError("threads: expected at least 1, got " + std::to_string(k));
        Pool::instance().set_default_threads(k);
      },
      py::arg("threads"), "Sets default_threads().");
}

// the dynamics of each state: RNEA, ABA, CRBA, g(q), M^-1
void bind_batch_dynamics(py::module_& m) {
  namespace rec = recursive;
  def3(
      m, "rnea", "QDD",
      [](const Model& mo, Data& d, const CVec& q, const CVec& qd, const CVec& a, double* out) {
        rec::inverse_dynamics(mo, d, q, qd, a);
        put(d.tau, out);
      },
      "(N, n) inverse dynamics tau of each state: Q, QD, QDD (N, n). N m.");
  def3(
      m, "aba", "TAU",
      [](const Model& mo, Data& d, const CVec& q, const CVec& qd, const CVec& t, double* out) {
        rec::forward_dynamics(mo, d, q, qd, t);
        put(d.qdd, out);
      },
      "(N, n) forward dynamics qdd of each state: Q, QD, TAU (N, n). rad/s^2.");
  def1(
      m, "crba", {0, 0},
      [](const Model& mo, Data& d, const CVec& q, double* out) {
        rec::mass_matrix(mo, d, q);
        put_matrix(d.M, out);
      },
      "(N, n, n) M(q) of each state: Q (N, n).");
  def1(
      m, "gravity", {0},
      [](const Model& mo, Data& d, const CVec& q, double* out) {
        rec::gravity(mo, d, q);
        put(d.g, out);
      },
      "(N, n) g(q) of each state. N m.");
  def1(
      m, "minv", {0, 0},
      [](const Model& mo, Data& d, const CVec& q, double* out) {
        rec::mass_matrix_inverse(mo, d, q);
        put_matrix(d.Minv, out);
      },
      "(N, n, n) M(q)^-1 of each state.");
}

// f(model, Q, QD, X) -> (N, 2, n, n): the two derivatives of each state (eldyn/batch.py splits)
template <typename Compute>
void def_derivatives(py::module_& m, const char* name, const char* x, Compute compute,
                     const char* doc) {
  m.def(
      name,
      [compute, x](PyModel& p, const py::object& Q, const py::object& QD, const py::object& X,
                   const py::object& threads, const py::object& out) {
        const long n = p.model.n();
        return run_batch<3>(p, {"Q", "QD", x}, {Q, QD, X}, {2, n, n}, threads, out,
                            [compute, n](const Model& mo, Data& d, const Rows3& r, double* out) {
                              compute(mo, d, CVec(r[0], n), CVec(r[1], n), CVec(r[2], n), out,
                                      out + n * n);
                            });
      },
      py::arg("model"), py::arg("Q"), py::arg("QD"), py::arg(x), kThreads, kOut, doc);
}

// the derivatives of inverse and forward dynamics of each state
void bind_batch_derivatives(py::module_& m) {
  namespace rec = recursive;
  def_derivatives(
      m, "rnea_derivatives", "QDD",
      [](const Model& mo, Data& d, const CVec& q, const CVec& qd, const CVec& a, double* dq,
         double* dqd) {
        rec::inverse_dynamics_derivatives(mo, d, q, qd, a);
        put_matrix(d.dtau_dq, dq);
        put_matrix(d.dtau_dqd, dqd);
      },
      "(N, 2, n, n) [dtau/dq, dtau/dqd] of each state: Q, QD, QDD (N, n).");
  def_derivatives(
      m, "aba_derivatives", "TAU",
      [](const Model& mo, Data& d, const CVec& q, const CVec& qd, const CVec& t, double* dq,
         double* dqd) {
        rec::forward_dynamics_derivatives(mo, d, q, qd, t);
        put_matrix(d.dqdd_dq, dq);
        put_matrix(d.dqdd_dqd, dqd);
      },
      "(N, 2, n, n) [dqdd/dq, dqdd/dqd] of each state: Q, QD, TAU (N, n).");
}

// the joint axes, the Christoffel symbols and the velocity terms of each state
void bind_batch_coriolis(py::module_& m) {
  namespace rec = recursive;
  def1(
      m, "jacobians", {6, 0},
      [](const Model& mo, Data& d, const CVec& q, double* out) {
        rec::jacobians(mo, d, q);
        put_matrix(d.J, out);
      },
      "(N, 6, n) the joint motion axes in the root frame (recursive.jacobians) of each state.");
  def1(
      m, "christoffel", {0, 0, 0},
      [](const Model& mo, Data& d, const CVec& q, double* out) {
        rec::christoffel(mo, d, q);
        put_christoffel(d, out);
      },
      "(N, n, n, n) c[s, i, j, k] = c_ijk of each state s.");
  def2(
      m, "coriolis_forces", {0},
      [](const Model& mo, Data& d, const CVec& q, const CVec& qd, double* out) {
        rec::coriolis_forces(mo, d, q, qd);
        put(d.Cqd, out);
      },
      "(N, n) C(q, qd) qd of each state.");
  def2(
      m, "bias_forces", {0},
      [](const Model& mo, Data& d, const CVec& q, const CVec& qd, double* out) {
        rec::bias_forces(mo, d, q, qd);
        put(d.b, out);
      },
      "(N, n) C(q, qd) qd + g(q) of each state.");
  def2(
      m, "coriolis_matrix", {0, 0},
      [](const Model& mo, Data& d, const CVec& q, const CVec& qd, double* out) {
        rec::coriolis_matrix(mo, d, q, qd);
        put_matrix(d.C, out);
      },
      "(N, n, n) C(q, qd) of each state.");
  def2(
      m, "mass_matrix_dot", {0, 0},
      [](const Model& mo, Data& d, const CVec& q, const CVec& qd, double* out) {
        rec::mass_matrix_dot(mo, d, q, qd);
        put_matrix(d.Mdot, out);
      },
      "(N, n, n) Mdot = C + C^T of each state.");
}

// the regressors of each state (recursive path): Y pi = tau, the Slotine-Li Y
void bind_batch_regressors(py::module_& m) {
  namespace rec = recursive;
  def_regressor(
      m, "inverse_dynamics_regressor",
      [](const Model& mo, Data& d, const CVec& q, const CVec& qd, const CVec& a, double* out) {
        rec::inverse_dynamics_regressor(mo, d, q, qd, a);
        put_matrix(d.Y, out);
      },
      "(N, n, P) the inverse-dynamics regressor Y of each state: Q, QD, QDD (N, n); "
      "Y[s] @ parameters(model) = rnea of state s. P = 15 nb.");
  def_reference_regressor(
      m, "slotine_li_regressor",
      [](const Model& mo, Data& d, const CVec& q, const CVec& qd, const CVec& v, const CVec& a,
         double* out) {
        rec::slotine_li_regressor(mo, d, q, qd, v, a);
        put_matrix(d.Y, out);
      },
      "(N, n, P) the Slotine-Li regressor Y(q, qd, qd_r, qdd_r) of each state: Q, QD, QD_R, "
      "QDD_R (N, n).");
}

// Lambda of one frame's task at each state
void bind_batch_task_space(py::module_& m) {
  m.def(
      "task_space_inertia",
      [](PyModel& p, const py::object& Q, const py::object& frame, const std::string& rows,
         const std::string& reference, double damping, const py::object& threads,
         const py::object& out) {
        const TaskFrame task{frame_arg(p.model, frame), task_rows_from_string(rows),
                             reference_arg(reference), damping};
        const long m = task_dimension(task.rows);
        return run_batch<1>(
            p, {"Q"}, {Q}, {m, m}, threads, out,
            [task, n = p.model.n()](const Model& mo, Data& d, const Rows1& r, double* out) {
              task_space_inertia(mo, d, CVec(r[0], n), task);
              put_matrix(d.Lambda, out);
            });
      },
      py::arg("model"), py::arg("Q"), py::arg("frame"), py::arg("rows") = "all",
      py::arg("reference") = "local_world_aligned", py::arg("damping") = 0.0, kThreads, kOut,
      "(N, m, m) Lambda of a frame's task (eldyn.task_space_inertia) at each state: Q (N, n).");
}

}  // namespace

// eldyn.batch: the submodule and its functions
void bind_batch(py::module_& parent) {
  py::module_ m = parent.def_submodule(
      "batch",
      "The per-state algorithms on (N, n) arrays, on a pool of threads (the GIL released).");
  bind_batch_threads(m);
  bind_batch_dynamics(m);
  bind_batch_coriolis(m);
  bind_batch_regressors(m);
  bind_batch_derivatives(m);
  bind_batch_task_space(m);
}

}  // namespace eldyn::python
