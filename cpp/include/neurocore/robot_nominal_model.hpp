// The nominal model of a URDF robot (nominal_model.hpp), through Pinocchio: the model RobotArm
// builds from the same URDF and RobotArmConfig, with ModelErrors applied (every link's mass and
// rotational inertia scaled, the payload left out when unknown, ν and κ scaled).
//
// Parameters θ = (π_1 .. π_n, ν_1 .. ν_n, κ_1 .. κ_n): π_i the 10 dynamic parameters of body i
// (Pinocchio's Inertia::toDynamicParameters(): m, m c, the rotational inertia at the joint
// frame), then the friction coefficients, so parameter_count() = 12 n. The regressor: with
// Y₀(q, v, a) Pinocchio's joint-torque regressor (Y₀ θ = M a + C(q, v) v + g) and C(q, q') q'r
// = B(q', q'r) the symmetric bilinear form whose diagonal is C(q, v) v, by polarization
//   Y = Y₀(q, 0, q''r) + ¼ [Y₀(q, q' + q'r, 0) - Y₀(q, q' - q'r, 0)]
// plus the friction columns diag(q'r) and diag(σ(q'r)) (the friction at the reference
// velocity, nominal_model.hpp); three regressor passes per tick.
//
// Optional component, in neurocore::robot with RobotArm (Pinocchio's headers stay out of this
// one). Not thread-safe: the per-tick calls share one preallocated Pinocchio workspace, so each
// controller owns its own clone(). The same Eigen alignment caveat as RobotArm.
#pragma once

#include <memory>
#include <string>

#include "neurocore/nominal_model.hpp"
#include "neurocore/robot_arm.hpp"

namespace neurocore {

class RobotNominalModel final : public NominalModelT<Dynamic> {
 public:
  // truth: the config of the RobotArm this models (ConfigError on a bad URDF, config or errors)
  static RobotNominalModel from_urdf_file(const std::string& path, const RobotArmConfig& truth,
                                          const ModelErrors& errors = {});
  static RobotNominalModel from_urdf_string(const std::string& urdf_xml,
                                            const RobotArmConfig& truth,
                                            const ModelErrors& errors = {});
  RobotNominalModel(const RobotNominalModel& other);
  RobotNominalModel(RobotNominalModel&& other) noexcept;
  RobotNominalModel& operator=(const RobotNominalModel& other);
  RobotNominalModel& operator=(RobotNominalModel&& other) noexcept;
  ~RobotNominalModel() override;

  std::unique_ptr<NominalModelT<Dynamic>> clone() const override;
  Eigen::Index joints() const noexcept override;
  Eigen::Index parameter_count() const noexcept override;
  const Eigen::VectorXd& parameters() const noexcept override;
  // the model's friction and payload: the truth's config with the errors applied
  const RobotArmConfig& config() const noexcept;

  void gravity_into(const Eigen::VectorXd& q, Eigen::VectorXd& g) noexcept override;
  void inverse_dynamics_into(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                             const Eigen::VectorXd& qdd, const Eigen::VectorXd& v,
                             Eigen::VectorXd& tau) noexcept override;
  void regressor_into(const Eigen::VectorXd& q, const Eigen::VectorXd& qd,
                      const Eigen::VectorXd& qr_d, const Eigen::VectorXd& qr_dd,
                      Regressor& Y) noexcept override;

  // Y₀(q, v, a) θ_rigid = M a + C(q, v) v + g: Pinocchio's regressor, n x 10 n (allocates).
  Eigen::MatrixXd rigid_body_regressor(const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                       const Eigen::VectorXd& a);
  // M(q) and C(q, q') of the model, by CRBA and Pinocchio's Coriolis matrix (allocate).
  Eigen::MatrixXd mass_matrix(const Eigen::VectorXd& q);
  Eigen::MatrixXd coriolis_matrix(const Eigen::VectorXd& q, const Eigen::VectorXd& qd);

 private:
  struct Impl;
  explicit RobotNominalModel(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace neurocore
