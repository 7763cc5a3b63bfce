// neurocore._core.VectorEnv: several copies of a closed loop stepped by one call
// (neurocore/vector_env.hpp), what neurocore.gym's NeurocoreEnv and VectorEnv run on. A fixed
// joint count N (2, 6, 7) takes the fixed-size VectorEnvT<N> with the fixed-size controllers and
// references (the two-link arm stepped itself, any other plant through FixedSizePlant<N>), as
// simulate() does; other counts VectorEnvT<Dynamic>.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "either.hpp"
#include "fields.hpp"
#include "neurocore/vector_env.hpp"

namespace neurocore::bind {

namespace {

// A writable C-contiguous array of dtype T and the given shape, or ValueError naming it: step()
// writes into the caller's arrays, so a converted copy would lose what it wrote.
template <class T>
T* out_buffer(py::array& a, std::vector<py::ssize_t> shape, const char* name) {
  bool ok = a.dtype().is(py::dtype::of<T>()) && (a.flags() & py::array::c_style) && a.writeable() &&
            a.ndim() == static_cast<py::ssize_t>(shape.size());
  for (std::size_t d = 0; ok && d < shape.size(); ++d) ok = a.shape(d) == shape[d];
  if (!ok) {
    std::string want = "(";
    for (std::size_t d = 0; d < shape.size(); ++d)
      want += std::to_string(shape[d]) + (d + 1 < shape.size() ? ", " : "");
    want += shape.size() == 1 ? ",)" : ")";
    throw py::value_error(std::string("VectorEnv.step: ") + name + " must be a writable " +
                          "C-contiguous " + std::string(py::str(py::dtype::of<T>())) +
                          " array of shape " + want);
  }
  return static_cast<T*>(a.mutable_data());
}

class BoundVectorEnv {
 public:
  BoundVectorEnv(const SimConfigT<Dynamic>& sim, const std::vector<py::object>& plants,
                 const std::vector<py::object>& references,
                 const std::vector<py::object>& controllers, const EnvConfig& env) {
    if (plants.size() != references.size() || plants.size() != controllers.size())
      throw py::value_error("VectorEnv: plants, references and controllers must be as many, got " +
                            std::to_string(plants.size()) + ", " +
                            std::to_string(references.size()) + " and " +
                            std::to_string(controllers.size()));
    sim.validate();
    n_ = sim.joints();
    for (std::size_t i = 0; i < plants.size(); ++i) {
      keep_.push_back(plants[i]);
      keep_.push_back(references[i]);
      keep_.push_back(controllers[i]);
      controllers_.push_back(controllers[i].is_none() ? nullptr
                                                      : &controllers[i].cast<AnyController&>());
    }
    for_joint_count(n_, [&](auto count) {
      constexpr int N = count;
      std::vector<EnvPartsT<N>> parts;
      for (std::size_t i = 0; i < plants.size(); ++i) {
        auto& plant = plants[i].cast<PlantT<Dynamic>&>();
        auto& reference = references[i].cast<AnyReference&>();
        EnvPartsT<N> p;
        if constexpr (N == Dynamic) {
          p.plant = &plant;
        } else {
          const auto* arm = dynamic_cast<const TwoLinkPlant*>(&plant);
          if constexpr (N == 2) {
            // the arm itself (TwoLinkPlant owns it, non-const): its step is the const one
            if (arm) p.plant = const_cast<TwoLinkArm*>(&arm->arm());
          }
          if (!arm && plant.joints() == N) {
            auto adapter = std::make_shared<FixedSizePlant<N>>(plant);
            p.plant = adapter.get();
            adapters_.push_back(std::move(adapter));
          }
        }
        p.reference = reference.get<N>();
        p.controller = controllers_[i] ? controllers_[i]->get<N>() : nullptr;
        if constexpr (N == Dynamic) {
          if (!p.reference || (controllers_[i] && !p.controller))
            throw py::value_error("VectorEnv: copy " + std::to_string(i) +
                                  ": the reference and controller must have " + std::to_string(n_) +
                                  " joints as SimConfig does");
        } else {
          if (!p.plant || !p.reference || (controllers_[i] && !p.controller))
            throw py::value_error("VectorEnv: copy " + std::to_string(i) +
                                  ": the plant, reference and controller must have " +
                                  std::to_string(N) + " joints as SimConfig does");
        }
        parts.push_back(p);
      }
      env_ = std::make_unique<VectorEnvT<N>>(to_fixed<SimConfigT, N>(sim), env, parts);
    });
  }

  Eigen::Index size() const {
    return visit_one(env_, [](const auto& e) { return e.size(); });
  }
  Eigen::Index joints() const { return n_; }
  bool done(Eigen::Index i) const {
    check_index(i);
    return visit_one(env_, [i](const auto& e) { return e.done(i); });
  }

  void reset(Eigen::Index i, const Eigen::VectorXd& q0, const Eigen::VectorXd& qd0,
             std::uint64_t seed) {
    check_index(i);
    if (q0.size() != n_ || qd0.size() != n_ || !q0.allFinite() || !qd0.allFinite())
      throw py::value_error("VectorEnv.reset: q0 and qd0 must be " + std::to_string(n_) +
                            " finite values each");
    const bool ok = visit_one(env_, [&](auto& e) {
      using V = Vector<count_of<decltype(e)>>;
      return e.reset(i, V(q0), V(qd0), seed);
    });
    if (!ok) throw std::logic_error("VectorEnv.reset refused a checked start (a neurocore bug)");
  }

  py::array_t<double> observation(Eigen::Index i) {
    check_index(i);
    py::array_t<double> obs(4 * n_);
    visit_one(env_, [&](auto& e) { e.observe(i, obs.mutable_data()); });
    return obs;
  }

  void step(const py::array_t<double, py::array::c_style | py::array::forcecast>& action,
            py::array& active, py::array& obs, py::array& reward, py::array& terminated,
            py::array& truncated, py::array& status, py::array& t) {
    const py::ssize_t m = size(), n = n_;
    if (action.ndim() != 2 || action.shape(0) != m || action.shape(1) != n)
      throw py::value_error("VectorEnv.step: action must have shape (" + std::to_string(m) + ", " +
                            std::to_string(n) + ")");
    const bool* on = out_buffer<bool>(active, {m}, "active");
    const EnvStepOut out{out_buffer<double>(obs, {m, 4 * n}, "obs"),
                         out_buffer<double>(reward, {m}, "reward"),
                         out_buffer<bool>(terminated, {m}, "terminated"),
                         out_buffer<bool>(truncated, {m}, "truncated"),
                         out_buffer<std::uint8_t>(status, {m}, "status"),
                         out_buffer<double>(t, {m}, "t")};
    visit_one(env_, [&](auto& e) { e.step(action.data(), on, out); });
    for (AnyController* c : controllers_)  // a Python base controller's law may have raised
      if (c) c->raise_pending();
  }

 private:
  void check_index(Eigen::Index i) const {
    if (i < 0 || i >= size())
      throw py::index_error("VectorEnv: copy " + std::to_string(i) + " of " +
                            std::to_string(size()));
  }

  Eigen::Index n_ = 0;
  std::vector<py::object> keep_;  // the plants, references and controllers the copies step
  std::vector<AnyController*> controllers_;
  // the FixedSizePlant<N> views of the plants of a fixed-size env (their type is N's)
  std::vector<std::shared_ptr<void>> adapters_;
  OneOwner<VectorEnvT> env_;
};

}  // namespace

void bind_vector_env(py::module_& m) {
  py::class_<BoundVectorEnv>(
      m, "VectorEnv",
      "Copies of one closed loop, each advanced by control_ticks plant ticks per step() "
      "call: what neurocore.gym's environments run on (use those: neurocore.gym.NeurocoreEnv, "
      "neurocore.gym.VectorEnv). Each copy steps plants[i] under references[i] with "
      "controllers[i] as its base (None: the action is the torque), the torque "
      "clipped to torque_limit, sim's noise and disturbance drawn as simulate() draws them "
      "from reset()'s seed. Every copy starts done: reset() it first.")
      .def(py::init([](const SimConfigT<Dynamic>& sim, const std::vector<py::object>& plants,
                       const std::vector<py::object>& references,
                       const std::vector<py::object>& controllers, int control_ticks,
                       std::int64_t max_steps, const Eigen::VectorXd& torque_limit,
                       const Eigen::VectorXd& tracking_weight,
                       const Eigen::VectorXd& velocity_weight, double torque_weight,
                       double state_bound) {
             EnvConfig env;
             env.control_ticks = control_ticks;
             env.max_steps = max_steps;
             env.torque_limit = torque_limit;
             env.tracking_weight = tracking_weight;
             env.velocity_weight = velocity_weight;
             env.torque_weight = torque_weight;
             env.state_bound = state_bound;
             return std::make_unique<BoundVectorEnv>(sim, plants, references, controllers, env);
           }),
           py::arg("sim"), py::arg("plants"), py::arg("references"), py::arg("controllers"),
           py::arg("control_ticks"), py::arg("max_steps"), py::arg("torque_limit"),
           py::arg("tracking_weight"), py::arg("velocity_weight"), py::arg("torque_weight"),
           py::arg("state_bound"))
      .def_property_readonly("size", &BoundVectorEnv::size, "how many copies")
      .def_property_readonly("n_joints", &BoundVectorEnv::joints)
      .def("done", &BoundVectorEnv::done, py::arg("i"),
           "copy i's episode has ended (or not started)")
      .def("reset", &BoundVectorEnv::reset, py::arg("i"), py::arg("q0"), py::arg("qd0"),
           py::arg("seed"),
           "start copy i at (q0, qd0), t = 0, its noise drawn from seed, its controller reset")
      .def("observation", &BoundVectorEnv::observation, py::arg("i"),
           "copy i's observation now: (q, qd, q_ref, qd_ref), 4 n values")
      .def("step", &BoundVectorEnv::step, py::arg("action"), py::arg("active"), py::arg("obs"),
           py::arg("reward"), py::arg("terminated"), py::arg("truncated"), py::arg("status"),
           py::arg("t"),
           "advance every active copy whose episode runs by one step under its row of action "
           "(size, n) in [-1, 1] (times torque_limit); writes each copy's entry of obs (size, "
           "4 n), reward, terminated, truncated (bool), status (uint8) and t (size,), arrays "
           "the caller allocated once; a copy not advanced gets its observation, reward 0, no "
           "flags. One call, no Python per copy.");
}

}  // namespace neurocore::bind
