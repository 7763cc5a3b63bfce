// The binding of a model-based controller (built as C(config, model) on a NominalModelT):
// AnyBaseline<C> holds the fixed-size C<2> or the Dynamic C<Dynamic>, bind_baseline<C> binds
// its class with the two constructors, config and model. Used by bind_baselines.cpp for PD +
// gravity, computed torque and Slotine-Li, and by every model-based controller's bind file
// (bind_pid_gravity.cpp; docs/adding.md).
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

// A baseline controller of either instantiation, built from a Dynamic config and a nominal
// model of the matching one.
template <template <int> class C>
class AnyBaseline final : public AnyController {
 public:
  using Config = typename C<Dynamic>::Config;
  AnyBaseline(const Config& config, const NominalModelT<2>& model) {
    if (config.joints() != 2)  // a fixed two-joint model: the config must be for two joints
      throw ConfigError("model: a two-joint model, but the config has n_joints = " +
                        std::to_string(config.joints()));
    typename C<2>::Config fixed;
    copy_fields(fixed, config);
    own_two_ = std::make_unique<C<2>>(fixed, model);
    two_ = own_two_.get();
  }
  // A Dynamic model of two joints (a two-link URDF robot's) gives the fixed-size controller
  // too, through TwoJointModel: simulate() runs every two-joint controller in the fixed-size
  // loop, which takes the controller's C<2> (it had none here once, and the run crashed).
  AnyBaseline(const Config& config, const NominalModelT<Dynamic>& model) {
    if (config.joints() == 2 && model.joints() == 2) {
      typename C<2>::Config fixed;
      copy_fields(fixed, config);
      own_two_ = std::make_unique<C<2>>(fixed, TwoJointModel(model));
      two_ = own_two_.get();
      return;
    }
    own_any_ = std::make_unique<C<Dynamic>>(config, model);
    any_ = own_any_.get();
  }
  // the config the controller runs with (either.hpp)
  Config config() const {
    return own_two_ ? dynamic_config<Config>(own_two_->config()) : own_any_->config();
  }
  C<2>* two_of() const noexcept { return own_two_.get(); }
  C<Dynamic>* any_of() const noexcept { return own_any_.get(); }
  // a copy of the controller's model, of its derived type (pybind11 downcasts the clone)
  py::object model() const {
    ensure_not_in_use(static_cast<const AnyController*>(this), "this controller");
    if (own_any_) return py::cast(own_any_->model().clone());
    if (const auto* wrapped = dynamic_cast<const TwoJointModel*>(&own_two_->model()))
      return py::cast(wrapped->wrapped().clone());  // the model as given, of its own type
    return py::cast(own_two_->model().clone());
  }

 private:
  std::unique_ptr<C<2>> own_two_;
  std::unique_ptr<C<Dynamic>> own_any_;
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
