// The binding of a model-based controller (built as C(config, model) on a NominalModelT):
// AnyBaseline<C> holds the fixed-size C<N> of a listed joint count or the Dynamic C<Dynamic>,
// bind_baseline<C> binds its class with the two constructors, config and model. Used by
// bind_baselines.cpp for PD + gravity, computed torque and Slotine-Li, and by every model-based
// controller's bind file (bind_pid_gravity.cpp; docs/adding.md).
#pragma once

#include <memory>
#include <string>

#include "either.hpp"
#include "fields.hpp"
#include "in_use.hpp"
#include "joints.hpp"
#include "neurocore/config_error.hpp"
#include "neurocore/nominal_model.hpp"

namespace neurocore::bind {

// A model-based controller of any instantiation, built from a Dynamic config and a nominal
// model: C<N> for the N for_joint_count chooses (either.hpp).
template <template <int> class C>
class AnyBaseline final : public AnyControllerHolding<C> {
 public:
  using Config = typename C<Dynamic>::Config;
  AnyBaseline(const Config& config, const NominalModelT<2>& model) {
    if (config.joints() != 2)  // a fixed two-joint model: the config must be for two joints
      throw ConfigError("model: a two-joint model, but the config has n_joints = " +
                        std::to_string(config.joints()));
    typename C<2>::Config fixed;
    copy_fields(fixed, config);
    this->template own<2>(std::make_unique<C<2>>(fixed, model));
  }
  // A Dynamic model of a fixed joint count (a two-link, 6- or 7-joint URDF robot's) gives the
  // fixed-size controller too, through FixedSizeModel: simulate() runs every controller of a
  // fixed count in the fixed-size loop, which takes the controller's C<N> (a two-joint one had
  // none here once, and the run crashed). A config and model that disagree go to C<Dynamic>,
  // whose constructor refuses them naming both counts.
  AnyBaseline(const Config& config, const NominalModelT<Dynamic>& model) {
    const Eigen::Index n = config.joints() == model.joints() ? config.joints() : -1;
    for_joint_count(n, [&](auto count) {
      constexpr int N = count;
      if constexpr (N == Dynamic) {
        this->template own<N>(std::make_unique<C<N>>(config, model));
      } else {
        typename C<N>::Config fixed;
        copy_fields(fixed, config);
        this->template own<N>(std::make_unique<C<N>>(fixed, FixedSizeModel<N>(model)));
      }
    });
  }
  // the config the controller runs with (either.hpp)
  Config config() const {
    return this->visit_of([](const auto& c) { return dynamic_config<Config>(c.config()); });
  }
  // a copy of the controller's model, of its derived type (pybind11 downcasts the clone)
  py::object model() const {
    ensure_not_in_use(static_cast<const AnyController*>(this), "this controller");
    return this->visit_of([](const auto& c) -> py::object {
      constexpr int N = count_of<decltype(c)>;
      if constexpr (N != Dynamic) {
        if (const auto* wrapped = dynamic_cast<const FixedSizeModel<N>*>(&c.model()))
          return py::cast(wrapped->wrapped().clone());  // the model as given, of its own type
      }
      return py::cast(c.model().clone());
    });
  }
};

// The controller class: built from (config, model) for either kind of model.
template <template <int> class C>
py::class_<AnyBaseline<C>, AnyController> bind_baseline(py::module_& m, const char* name,
                                                        const char* doc) {
  using Any = AnyBaseline<C>;
  using Config = typename Any::Config;
  py::class_<Any, AnyController> controller(m, name, doc);
  controller
      .def(py::init<const Config&, const NominalModelT<2>&>(), py::arg("config"), py::arg("model"))
      .def(py::init<const Config&, const NominalModelT<Dynamic>&>(), py::arg("config"),
           py::arg("model"))
      // a copy: a write to a built controller's config would skip its validation (issue 20)
      .def_property_readonly(
          "config",
          [name = std::string(name)](const Any& c) {
            return FieldValue<Config>{read_only_copy(
                c.config(), "build a new " + name +
                                " from a changed copy: c = copy.copy(controller.config); ...; " +
                                name + "(c, model)")};
          },
          "A read-only copy of the configuration the controller was built with (a write raises "
          "AttributeError: build a new controller from copy.copy(controller.config)).")
      // the model is copied into the controller (clone()): later changes to the Python object
      // do not reach it
      .def_property_readonly("model", &Any::model, "A copy of the controller's nominal model.");
  return controller;
}

}  // namespace neurocore::bind
