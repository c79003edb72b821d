// hydrolink._core: the Python binding of driver::Session (docs/python.md). The package around it
// (python/hydrolink/) adds the environments; hydrolink/_core.pyi documents the types.
//
// particles() hands out read-only NumPy views of the simulation's own arrays. Before anything
// changes the world (step, advance, restore, reset), a world whose last views are still alive
// gives their memory to them and goes on with a copy: views never dangle and never change,
// and the copy is made only when views are kept past a step.
#include "hydrolink/driver/session.hpp"
#include "hydrolink/input_error.hpp"
#include "hydrolink/io/output_error.hpp"
#include "hydrolink/sph/time_step.hpp"

#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;
using namespace hydrolink;

namespace {

// The owner of the memory a particles() call's views point into: the world (the memory is
// the simulation's) until the world next changes, then the particles it handed over.
struct ParticleMemory {
  py::object world;
  std::optional<sph::FluidParticles> held;
};

struct Particles {
  py::array position, velocity, density, pressure, id, phase;
};

struct Links {
  std::vector<std::string> names;
  py::array position, orientation, linear_velocity, angular_velocity, force, torque;
};

struct Joints {
  std::vector<std::string> names;
  py::array position, velocity, effort;
};

// "model::link" or "model::joint", as the world file scopes them.
template <class Item>
std::string scoped_name(const Item &item) {
  return item.model + "::" + item.name;
}

// A read-only array over `data`, kept alive by `base`.
template <class T>
py::array view(const T *data, std::vector<py::ssize_t> shape, const py::object &base) {
  std::vector<py::ssize_t> strides(shape.size(), sizeof(T));
  if (shape.size() == 2) strides[0] = shape[1] * sizeof(T);
  py::array a(py::dtype::of<T>(), shape, strides, data, base);
  a.attr("setflags")(py::arg("write") = false);
  return a;
}

template <class T>
py::array owned(std::vector<T> values, std::vector<py::ssize_t> shape) {
  py::array_t<T> a(shape);
  std::copy(values.begin(), values.end(), a.mutable_data());
  return a;
}

class World {
 public:
  World(const std::string &path, std::optional<int> threads) : threads_(threads) {
    if (threads && *threads < 1) throw std::invalid_argument("threads must be at least 1");
    py::gil_scoped_release release;
    session_.emplace(path);
    for (std::size_t j = 0; j < config().joints.size(); ++j)
      if (config().joints[j].dofs == 1) joints_.push_back(j);
  }

  double time() const { return world().fluid.time(); }
  double dt() const { return world().fluid.clock().dt; }
  const driver::World &world() const { return session_->world(); }
  const scene::WorldConfig &config() const { return world().config; }

  void step(std::optional<double> max_dt) {
    changing([&] { session_->step(max_dt.value_or(std::numeric_limits<double>::infinity())); });
  }
  // Ctrl-C stops a long advance between two steps (KeyboardInterrupt).
  void advance(double seconds) {
    changing([&] {
      session_->advance(seconds, [] {
        py::gil_scoped_acquire gil;
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      });
    });
  }
  py::bytes save() const {
    std::string bytes;
    {
      py::gil_scoped_release release;
      bytes = session_->save();
    }
    return py::bytes(bytes);
  }
  void restore(const py::bytes &state) {
    std::string bytes = state;
    changing([&] { session_->restore(bytes); });
  }
  void reset() {
    changing([&] { session_->reset(); });
  }
  void write_frame(const std::filesystem::path &dir) {
    py::gil_scoped_release release;
    session_->write_frame(dir);
  }

  Particles particles(const py::object &self) {
    // Views handed out since the last change share one owner: one detach serves them all.
    py::object memory = views_ ? views_() : py::none();
    if (memory.is_none()) {
      memory = py::cast(ParticleMemory{self, std::nullopt});
      views_ = py::weakref(memory);
    }
    const sph::FluidParticles &p = world().fluid.particles();
    const auto n = static_cast<py::ssize_t>(p.size());
    static_assert(sizeof(Vec3f) == 3 * sizeof(float));
    const auto *x = reinterpret_cast<const float *>(p.x.data());
    const auto *v = reinterpret_cast<const float *>(p.v.data());
    return {view(x, {n, 3}, memory),
            view(v, {n, 3}, memory),
            view(p.density.data(), {n}, memory),
            view(p.pressure.data(), {n}, memory),
            view(p.id.data(), {n}, memory),
            view(p.phase.data(), {n}, memory)};
  }

  Links links() const {
    const driver::World &w = world();
    std::vector<rigid::LinkState> states;
    if (w.rigid) w.rigid->read_links(states);
    const std::size_t k = states.size();
    Links out;
    std::vector<double> x, q, v, omega, f, tau;
    for (std::size_t i = 0; i < k; ++i) {
      out.names.push_back(scoped_name(config().links[i]));
      const Eigen::Quaterniond r(states[i].pose.rotation());
      const Vec3 p = states[i].pose.translation();
      x.insert(x.end(), p.data(), p.data() + 3);
      q.insert(q.end(), {r.w(), r.x(), r.y(), r.z()});
      v.insert(v.end(), states[i].linear_velocity.data(), states[i].linear_velocity.data() + 3);
      omega.insert(omega.end(), states[i].angular_velocity.data(),
                   states[i].angular_velocity.data() + 3);
      const rigid::Wrench wrench =
          i < w.exchange.wrenches.size() ? w.exchange.wrenches[i] : rigid::Wrench{};
      f.insert(f.end(), wrench.force.data(), wrench.force.data() + 3);
      tau.insert(tau.end(), wrench.torque.data(), wrench.torque.data() + 3);
    }
    const auto n = static_cast<py::ssize_t>(k);
    out.position = owned(x, {n, 3}), out.orientation = owned(q, {n, 4});
    out.linear_velocity = owned(v, {n, 3}), out.angular_velocity = owned(omega, {n, 3});
    out.force = owned(f, {n, 3}), out.torque = owned(tau, {n, 3});
    return out;
  }

  Joints joints() const {
    const driver::World &w = world();
    std::vector<rigid::JointState> states;
    if (w.rigid) w.rigid->read_joints(states);
    Joints out;
    std::vector<double> x, v, effort;
    for (std::size_t j : joints_) {
      out.names.push_back(scoped_name(config().joints[j]));
      x.push_back(j < states.size() ? states[j].position : 0.0);
      v.push_back(j < states.size() ? states[j].velocity : 0.0);
      effort.push_back(j < w.exchange.efforts.size() ? w.exchange.efforts[j] : 0.0);
    }
    const auto n = static_cast<py::ssize_t>(joints_.size());
    out.position = owned(x, {n}), out.velocity = owned(v, {n}), out.effort = owned(effort, {n});
    return out;
  }

  // `values` (and `rates`): a mapping from joint name to value, or one value per joints() entry.
  void set_joints(const py::object &values, const py::object &rates,
                  control::JointOverride::Kind kind, std::optional<control::PdGains> gains) {
    const std::vector<std::pair<std::size_t, double>> set = per_joint(values, "values");
    std::vector<double> rate(config().joints.size(), 0.0);
    if (!rates.is_none())
      for (const auto &[j, value] : per_joint(rates, "velocities")) rate[j] = value;
    for (const auto &[j, value] : set)
      session_->controllers().set_override(j, {kind, value, rate[j], gains});
  }

 private:
  // Runs `change` without the GIL, once the last views no longer see the simulation's memory.
  template <class F>
  void changing(F &&change) {
    detach_views();
    if (threads_) omp_set_num_threads(*threads_);
    py::gil_scoped_release release;
    change();
  }

  void detach_views() {
    if (!views_) return;
    py::object memory = views_();
    views_ = py::weakref();
    if (memory.is_none()) return;
    auto &m = memory.cast<ParticleMemory &>();
    sph::FluidParticles &p = session_->particles();
    m.held.emplace(std::move(p));  // the views' buffers move with the vectors
    p = *m.held;
    m.world = py::none();
  }

  std::vector<std::pair<std::size_t, double>> per_joint(const py::object &values,
                                                        const std::string &what) const {
    std::vector<std::pair<std::size_t, double>> out;
    if (py::isinstance<py::dict>(values)) {
      for (const auto &[name, value] : values.cast<py::dict>())
        out.emplace_back(joint_named(py::str(name)), value.cast<double>());
    } else {
      const auto array = py::array_t<double, py::array::forcecast>::ensure(values);
      if (!array || array.ndim() != 1 || static_cast<std::size_t>(array.shape(0)) != joints_.size())
        throw py::value_error(what + ": expected a dict of joint names or a sequence of " +
                              std::to_string(joints_.size()) + " numbers, one per joints() entry");
      for (std::size_t i = 0; i < joints_.size(); ++i) out.emplace_back(joints_[i], array.at(i));
    }
    for (const auto &[j, value] : out)
      if (!std::isfinite(value)) throw py::value_error(what + ": joint commands must be finite");
    return out;
  }

  std::size_t joint_named(const std::string &name) const {
    std::string known;
    for (std::size_t j : joints_) {
      const std::string joint = scoped_name(config().joints[j]);
      if (name == joint) return j;
      known += (known.empty() ? "" : ", ") + joint;
    }
    throw py::key_error("no joint '" + name + "' with one degree of freedom (joints: " + known +
                        ")");
  }

  std::optional<int> threads_;
  std::optional<driver::Session> session_;
  std::vector<std::size_t> joints_;  // config.joints indices of the one-freedom joints
  py::weakref views_;                // the last particles() call's ParticleMemory
};

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "hydrolink: SPH fluids coupled with articulated rigid bodies (docs/python.md)";
  py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  py::register_exception<sph::DivergenceError>(m, "DivergenceError", PyExc_RuntimeError);
  py::register_exception<io::OutputError>(m, "OutputError", PyExc_OSError);

  py::class_<ParticleMemory>(m, "_ParticleMemory");
  py::class_<Particles>(m, "Particles", "Read-only views of the fluid particles (storage order)")
      .def_readonly("position", &Particles::position, "(N, 3) float32, m")
      .def_readonly("velocity", &Particles::velocity, "(N, 3) float32, m/s")
      .def_readonly("density", &Particles::density, "(N,) float32, kg/m^3")
      .def_readonly("pressure", &Particles::pressure, "(N,) float32, Pa")
      .def_readonly("id", &Particles::id, "(N,) int32, unique over the run")
      .def_readonly("phase", &Particles::phase, "(N,) uint8, index of the particle's <fluid>");
  py::class_<Links>(m, "Links", "The moving links now, and the fluid's wrench of the last step")
      .def_readonly("names", &Links::names)
      .def_readonly("position", &Links::position, "(K, 3) link frame origins, m")
      .def_readonly("orientation", &Links::orientation, "(K, 4) quaternions w, x, y, z")
      .def_readonly("linear_velocity", &Links::linear_velocity, "(K, 3) of the centre of mass")
      .def_readonly("angular_velocity", &Links::angular_velocity, "(K, 3) rad/s")
      .def_readonly("force", &Links::force, "(K, 3) fluid force of the last step, N")
      .def_readonly("torque", &Links::torque, "(K, 3) about the centre of mass, N m");
  py::class_<Joints>(m, "Joints", "The joints with one degree of freedom, in world order")
      .def_readonly("names", &Joints::names)
      .def_readonly("position", &Joints::position, "(J,) rad or m")
      .def_readonly("velocity", &Joints::velocity, "(J,) rad/s or m/s")
      .def_readonly("effort", &Joints::effort, "(J,) applied in the last rigid step, N m or N");

  using Kind = control::JointOverride::Kind;
  py::class_<World>(m, "World", "A hydrolink world, stepped from Python")
      .def(py::init<const std::string &, std::optional<int>>(), py::arg("path"),
           py::arg("threads") = py::none(),
           "Loads and builds the world; InputError as `hydrolink run` exits 2. threads: OpenMP "
           "threads of this world's steps (default: OMP_NUM_THREADS, else all cores)")
      .def_property_readonly("time", &World::time, "Simulated time, s")
      .def_property_readonly("dt", &World::dt, "The last step's time step, s")
      .def_property_readonly(
          "steps", [](const World &w) { return w.world().fluid.steps(); },
          "Fluid steps (exchanges) taken since t = 0")
      .def_property_readonly(
          "frame_rate", [](const World &w) { return w.config().output.rate; },
          "The world's <output><rate>, frames per simulated second")
      .def_property_readonly(
          "end_time", [](const World &w) { return w.config().end_time; },
          "The world's <end_time>, s (nothing stops a World there)")
      .def_property_readonly(
          "warnings", [](const World &w) { return w.config().warnings; },
          "What `hydrolink run` would warn about on loading the world")
      .def("step", &World::step, py::arg("max_dt") = py::none(),
           "One coupled exchange, no longer than max_dt and ending no later than the next frame "
           "time. DivergenceError when the run blows up")
      .def("advance", &World::advance, py::arg("seconds"),
           "Steps until `seconds` more are simulated, the last step landing on it")
      .def(
          "particles", [](py::object self) { return self.cast<World &>().particles(self); },
          "Read-only views without copies of the fluid particles, in storage order; they keep "
          "the state of the call after the world steps on (docs/python.md)")
      .def("links", &World::links, "The moving links now, with the fluid's last wrench")
      .def("joints", &World::joints, "The joints with one degree of freedom now")
      .def(
          "set_joint_efforts",
          [](World &w, const py::object &e) {
            w.set_joints(e, py::none(), Kind::kEffort, std::nullopt);
          },
          py::arg("efforts"),
          "Efforts for the next step() or advance(), replacing the controllers' for the joints "
          "named (a dict by name, or one per joints() entry)")
      .def(
          "set_joint_targets",
          [](World &w, const py::object &x, const py::object &v, std::optional<double> kp,
             std::optional<double> kd) {
            if (kp.has_value() != kd.has_value())
              throw py::value_error("set_joint_targets: give both kp and kd, or neither");
            if (kp && !(*kp >= 0.0 && *kd >= 0.0 && std::isfinite(*kp) && std::isfinite(*kd)))
              throw py::value_error("set_joint_targets: kp and kd must be finite and >= 0");
            w.set_joints(x, v, Kind::kTarget,
                         kp ? std::optional(control::PdGains{*kp, *kd}) : std::nullopt);
          },
          py::arg("targets"), py::arg("velocities") = py::none(), py::arg("kp") = py::none(),
          py::arg("kd") = py::none(),
          "Targets (and rates) for the next step() or advance(), held by PD control at every "
          "rigid step; default gains from each joint's inertia")
      .def("save", &World::save, "The whole state, as bytes")
      .def("restore", &World::restore, py::arg("state"),
           "Back to a save() of this world; the steps that follow repeat bit for bit")
      .def("reset", &World::reset, "Back to t = 0, without reading the world again")
      .def("write_frame", &World::write_frame, py::arg("dir"),
           "Writes the current state as the next frame into dir, as `hydrolink run` does");
}
