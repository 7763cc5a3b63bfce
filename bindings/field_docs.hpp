// The docstring of every bound field: its symbol in the paper (docs/theory.md), its meaning,
// its shape and its unit. One table by class name, so that every class bound under a name, in
// any module and for any joint count, gets the same docs: value_type() (fields.hpp) looks each
// field up when it creates the property, document_fields() sets them on read-only properties.
// An entry whose field a build does not bind is harmless; a bound field without an entry has
// no docstring, which tests/python/test_field_docs.py refuses.
//
// Units: the network's input is the torque, u = τ, added to x̂' with unit gain (1 N m counts
// as 1 rad/s², theory §7), and the Lyapunov / Riccati solutions P and Pc are dimensionless;
// the units of the gains follow (theory §1). Shapes: n is the joint count (2 for the paper's
// arm). Docstrings are reStructuredText for Sphinx: abs(x), never |x|.
#pragma once

#include <pybind11/pybind11.h>

#include <cstring>
#include <string>

namespace neurocore::bind {

struct FieldDoc {
  const char* type;
  const char* field;
  const char* doc;
};

// clang-format off
inline constexpr FieldDoc kFieldDocs[] = {
    // ArmParams, theory §2 (the two-link arm: shapes (2,))
    {"ArmParams", "m1", "m1: mass of link 1, a solid cylinder [kg]"},
    {"ArmParams", "m2", "m2: mass of link 2, a solid cylinder [kg]"},
    {"ArmParams", "l1", "l1: length of link 1 [m]"},
    {"ArmParams", "l2", "l2: length of link 2 [m]"},
    {"ArmParams", "r1", "r1: radius of link 1 (its inertia about the joint is "
                        "m1 (r1²/4 + l1²/3)) [m]"},
    {"ArmParams", "r2", "r2: radius of link 2 [m]"},
    {"ArmParams", "m_load", "m_L: point payload at the tip of link 2; 0 is none [kg]"},
    {"ArmParams", "g", "g: gravitational acceleration in G(q) [m/s²]"},
    {"ArmParams", "nu", "ν_i: viscous friction of F(q') = ν q' + κ sgn(q'), (2,) [N m s/rad]"},
    {"ArmParams", "kappa", "κ_i: Coulomb friction of F(q'), (2,) [N m]"},
    {"ArmParams", "friction_model", "FrictionModel of F's Coulomb term: sign, κ sgn(q') (the "
                                    "paper's), or smooth, κ tanh(q'/ε)"},
    {"ArmParams", "friction_epsilon", "ε of the smooth friction model κ tanh(q'/ε) [rad/s]"},

    // ArmState, eq. (2): the state of every plant
    {"ArmState", "q", "q: joint positions, (n,) [rad] (or [m] for a prismatic joint); for the "
                      "two-link arm q1 from the horizontal, q2 relative to link 1; for a robot "
                      "in joint_names() order"},
    {"ArmState", "qd", "q': joint velocities, (n,) [rad/s] (or [m/s])"},

    // SafetyConfig (theory §9.3)
    {"SafetyConfig", "torque_limit", "per-joint limit abs(τ_i) <= torque_limit_i: the torque is "
                                     "clipped (Status.torque_limited); inf is off (the default), "
                                     "(n,) [N m]"},
    {"SafetyConfig", "measurement_bound",
     "a measured abs(q_i) or abs(q'_i), or a reference abs(q*_i), abs(q*'_i) or abs(q*''_i), "
     "above this is treated like NaN (Status.measurement_fault) [rad, rad/s or rad/s², "
     "as the quantity]"},
    {"SafetyConfig", "fault_torque", "FaultTorque of a fault tick: hold_last repeats the last "
                                     "valid torque, zero commands 0"},
    {"SafetyConfig", "max_hold_ticks", "consecutive fault ticks after which the controller "
                                       "commands safe_torque and latches Status.fault_timeout "
                                       "(100: 10 ms at 10 kHz) [ticks]"},
    {"SafetyConfig", "safe_torque", "torque while the fault timeout is latched; finite and "
                                    "within torque_limit, (n,) [N m]"},
    {"SafetyConfig", "recovery_ticks", "consecutive valid ticks that clear the fault-timeout "
                                       "latch; the last of them commands the normal torque "
                                       "[ticks]"},

    // ControlOutput, theory §4
    {"ControlOutput", "tau", "τ: the torque to apply, u1 + u2 after the limits (or the fault "
                             "torque), always finite, (n,) [N m]"},
    {"ControlOutput", "u1", "u1 of eq. (28): direct linearization φ - A x* - W σ (hybrid; 0 "
                            "for PD and on a fault tick), (n,) [N m]"},
    {"ControlOutput", "u2", "u2 of eqs. (34)/(35): sliding-mode compensator -k Pc⁻¹ sat(Δ*/δ) "
                            "(hybrid; 0 for PD and on a fault tick), (n,) [N m]"},
    {"ControlOutput", "delta_star", "Δ* = q̄ - x* = e' + Λ e: the sliding variable (hybrid; 0 "
                                    "for PD and on a fault tick), (n,) [rad/s]"},
    {"ControlOutput", "status", "Status flags of the tick (flag bits; Status.ok is none)"},

    // PDConfig, eq. (36)
    {"PDConfig", "kp", "kp of eq. (36), τ = -kp (q - q*) - kd (q' - q*'): position gain "
                       "[N m/rad]"},
    {"PDConfig", "kd", "kd of eq. (36): velocity gain [N m s/rad]"},
    {"PDConfig", "safety", "SafetyConfig: torque limits and what a fault tick commands"},

    // The baselines, theory §11 (p: the nominal model's parameter count)
    {"ModelErrors", "mass_scale", "the model's link masses and inertias = the truth's times "
                                  "this, > 0 [dimensionless]"},
    {"ModelErrors", "payload_known", "flag: False leaves the truth's tip payload out of the "
                                     "model"},
    {"ModelErrors", "friction_scale", "the model's ν and κ = the truth's times this; 0 is "
                                      "friction unknown [dimensionless]"},
    {"PDGravityConfig", "kp", "Kp of τ = -Kp e - Kd e' + ĝ(q), per joint, (n,) [N m/rad]"},
    {"PDGravityConfig", "kd", "Kd of τ = -Kp e - Kd e' + ĝ(q), per joint, (n,) [N m s/rad]"},
    {"PDGravityConfig", "safety", "SafetyConfig: torque limits and what a fault tick commands"},
    {"ComputedTorqueConfig", "kp", "Kp = ω² of e'' + Kd e' + Kp e = 0 (exact model), per "
                                   "joint, (n,) [1/s²]"},
    {"ComputedTorqueConfig", "kd", "Kd = 2ω of e'' + Kd e' + Kp e = 0, per joint, (n,) [1/s]"},
    {"ComputedTorqueConfig", "safety", "SafetyConfig: torque limits and what a fault tick "
                                       "commands"},
    {"SlotineLiConfig", "Lambda", "Λ of s = e' + Λ e and q'r = q*' - Λ e, per joint, (n,) "
                                  "[1/s]"},
    {"SlotineLiConfig", "k", "K of the feedback -K s, per joint, (n,) [N m s/rad]"},
    {"SlotineLiConfig", "Gamma", "Γ of θ̂' = -Γ Yᵀ s: symmetric positive semidefinite, (p, p); "
                                 "0 turns adaptation off [θ² per (N m rad/s s), per entry]"},
    {"SlotineLiConfig", "theta_min", "lower bounds of the projection box of θ̂, (p,) or empty "
                                     "(no projection); -inf leaves one open [θ's units]"},
    {"SlotineLiConfig", "theta_max", "upper bounds of the projection box of θ̂, (p,) or empty; "
                                     "the model's θ must lie in the box [θ's units]"},
    {"SlotineLiConfig", "safety", "SafetyConfig: torque limits and what a fault tick commands"},

    // HybridConfig, eqs. (26)-(35), theory §4
    {"HybridConfig", "identifier", "IdentifierConfig of the DNN of eq. (5) the controller owns; "
                                   "its Λ and A are the controller's too"},
    {"HybridConfig", "k", "k in eqs. (34)/(35): sliding-mode gain, u2 = -k Pc⁻¹ sat(Δ*/δ) "
                          "[N m]; Theorem 2 needs k > λmax(Pc)·sup‖d‖"},
    {"HybridConfig", "delta", "δ in eq. (35): boundary-layer width of sat(Δ*/δ); once inside "
                              "the layer abs(e_i) <= δ/λ_i [rad/s]"},
    {"HybridConfig", "Qc", "Qc in Aᵀ Pc + Pc A = -Qc, the Lyapunov equation that gives the Pc "
                           "of u2, (n, n) [1/s] (Pc dimensionless)"},
    {"HybridConfig", "switching", "SwitchingLaw of u2: boundary_layer, sat(Δ*/δ) of eq. (35), "
                                  "or sign, sgn(Δ*) of eq. (34), which chatters"},
    {"HybridConfig", "learning", "flag: False freezes W at W(0) (K̄ = 0, no leakage)"},
    {"HybridConfig", "neural_term", "flag: False leaves W σ out of u1 (u1 = φ - A x*): the "
                                    "sliding-mode compensator alone"},
    {"HybridConfig", "u1_regressor",
     "which σ u1 cancels: identifier = the identifier's own regressor (σ(q̄) series-parallel, "
     "σ(x̂) parallel), xhat = σ(x̂) always, the printed law"},
    {"HybridConfig", "safety", "SafetyConfig: torque limits and what a fault tick commands"},

    // IdentifierConfig, eqs. (3), (5), (6), (8), (12), theory §3
    {"IdentifierConfig", "structure", "IdentifierStructure: parallel, σ(x̂) in "
                                      "x̂' = A x̂ + W σ + u (the paper's), or series_parallel, "
                                      "σ(q̄) (Remark 2)"},
    {"IdentifierConfig", "A", "A in eq. (5): the network's stable (Hurwitz) linear part, "
                              "(n, n) [1/s]"},
    {"IdentifierConfig", "sigma_a", "a_i of σ_i(z) = a_i / (1 + exp(-b_i z_i)) - c_i, eq. (6): "
                                    "the sigmoid's range, (n,) [dimensionless]"},
    {"IdentifierConfig", "sigma_b", "b_i of eq. (6): the sigmoid's steepness, z being x̂ or q̄, "
                                    "(n,) [s/rad]"},
    {"IdentifierConfig", "sigma_c", "c_i of eq. (6): the sigmoid's offset, (n,) "
                                    "[dimensionless]"},
    {"IdentifierConfig", "Lambda", "diagonal of Λ in eq. (3), q̄ = q' + Λ q: positive filter "
                                   "gains, (n,) [1/s]"},
    {"IdentifierConfig", "gain_source", "GainSource of K̄: direct, K_bar as given (Remark 3), "
                                        "or solved, K̄ = K P with P from the Riccati "
                                        "(parallel) or Lyapunov (series-parallel) equation"},
    {"IdentifierConfig", "K_bar", "K̄ = K P of the learning law W' = -s K̄ Δ σᵀ, used as given "
                                  "when gain_source is direct, (n, n) [1/s²]"},
    {"IdentifierConfig", "K", "K in eq. (12): K̄ = K P when gain_source is solved, (n, n) "
                              "[1/s²] (P dimensionless)"},
    {"IdentifierConfig", "W_bar", "W̄ of eq. (8), the bound on the ideal weights; "
                                  "R = W̄ + Λf⁻¹ in the Riccati equation, (n, n) [1/s]"},
    {"IdentifierConfig", "Lambda_f", "Λf of A2, the modelling error's weight; R = W̄ + Λf⁻¹, "
                                     "(n, n) [s]"},
    {"IdentifierConfig", "D_sigma", "Dσ of A1, the sigmoid's Lipschitz bound; Q = Q0 + Dσ, "
                                    "(n, n) [1/s]"},
    {"IdentifierConfig", "Q0", "Q0 of A3: Q = Q0 + Dσ, and the dead zone: W learns only while "
                               "‖Δ‖ > sqrt(η̄ / λmin(Q0)), (n, n) [1/s]"},
    {"IdentifierConfig", "eta_bar", "η̄ of A2: the modelling-error bound; the dead zone is "
                                    "sqrt(η̄ / λmin(Q0)) in rad/s [rad²/s³]"},
    {"IdentifierConfig", "xhat0", "x̂(0): the network's initial state, an estimate of q̄, (n,) "
                                  "[rad/s]"},
    {"IdentifierConfig", "W0", "W(0): the initial weights, (n, n) [rad/s²] (σ is "
                               "dimensionless, and u = τ enters x̂' with unit gain)"},
    {"IdentifierConfig", "leakage", "σ_w of the σ-modification W' = -s K̄ Δ σᵀ - σ_w K̄ W "
                                    "(beyond the paper; 0 is off) [s]"},
    {"IdentifierConfig", "w_max", "W_max: W is projected onto ‖W‖_F <= W_max (beyond the "
                                  "paper; inf is off) [rad/s²]"},
    {"IdentifierConfig", "xhat_bound", "divergence guard: an update that takes some abs(x̂_i) "
                                       "beyond it is rejected (Status.identifier_fault) "
                                       "[rad/s]"},
    {"IdentifierConfig", "w_bound", "divergence guard: an update that takes ‖W‖_F beyond it "
                                    "is rejected (Status.identifier_fault) [rad/s²]"},

    // ReferenceSample and the references (theory §4, §5)
    {"ReferenceSample", "q", "q*: the reference angles, (n,) [rad]"},
    {"ReferenceSample", "qd", "q*': the reference velocities, (n,) [rad/s]"},
    {"ReferenceSample", "qdd", "q*'': the reference accelerations, (n,) [rad/s²]"},
    {"SinusoidReference", "amplitude", "amplitude_i of q*_i = offset_i + amplitude_i "
                                       "sin(frequency_i t + phase_i), (n,) [rad]"},
    {"SinusoidReference", "frequency", "frequency_i: the angular frequency ω_i of "
                                       "sin(ω_i t + phase_i), ω = 2π f, (n,) [rad/s]"},
    {"SinusoidReference", "phase", "phase_i of sin(frequency_i t + phase_i), (n,) [rad]"},
    {"SinusoidReference", "offset", "offset_i: the centre of q*_i, (n,) [rad]"},
    {"ConstantReference", "value", "q*: the set point, (n,) [rad]"},
    {"SampledReference", "times", "the sample times t, strictly increasing, (N,) [s]"},
    {"SampledReference", "values", "q* at the sample times, (N, n) [rad]"},

    // SimConfig and Disturbance (theory §5, §9.2; shapes (n,): 2 for the two-link simulator)
    {"SimConfig", "dt", "control and integration step, at most 1e-2 (1e-4: 10 kHz) [s]"},
    {"SimConfig", "duration", "simulated time [s]"},
    {"SimConfig", "log_every", "record every log_every-th tick [ticks]"},
    {"SimConfig", "integrator", "Integrator of the plant: rk4 (the default) or "
                                "semi_implicit_euler; the torque is held over the step"},
    {"SimConfig", "q0", "q(0): initial joint angles, (n,) [rad]"},
    {"SimConfig", "qd0", "q'(0): initial joint velocities, (n,) [rad/s]"},
    {"SimConfig", "noise_std_q", "standard deviation of the Gaussian measurement noise on q, "
                                 "white at the control rate, (n,) [rad]"},
    {"SimConfig", "noise_std_qd", "standard deviation of the Gaussian measurement noise on q', "
                                  "(n,) [rad/s]"},
    {"SimConfig", "disturbance", "Disturbance: the external joint torque d(t) on the plant "
                                 "(the controller and identifier do not see it)"},
    {"SimConfig", "seed", "seeds the measurement noise and the random disturbance (an "
                          "integer, dimensionless)"},
    {"SimConfig", "max_log_bytes", "cap on the log, which is allocated before the loop: a run "
                                   "whose log needs more is refused (default 4 GiB) [bytes]"},
    {"SimConfig", "control_every", "the control period in plant steps: the controller (and the "
                                   "observer) runs every control_every-th tick with dt = "
                                   "control_every dt, its torque held between (1: every tick) "
                                   "[ticks]"},
    {"SimConfig", "actuator_time_constant", "T_a of the first-order torque lag tau_applied' = "
                                            "(tau_cmd - tau_applied) / T_a, integrated exactly "
                                            "over each plant step, from rest (0: off) [s]"},
    {"SimConfig", "torque_rate_limit", "bound on abs(tau_applied') per joint, after the lag "
                                       "(inf: off), (n,) [N m/s]"},
    {"SimConfig", "encoder_resolution", "angle per encoder count: the controller sees q rounded "
                                        "to a multiple of it and q' = the difference of two "
                                        "readings / the control period (0 on the first), not "
                                        "the true velocity (0: off) [rad]"},
    {"Disturbance", "constant", "constant torque, (n,) [N m]"},
    {"Disturbance", "sine_amplitude", "amplitude of the sine torque sine_amplitude_i "
                                      "sin(sine_frequency_i t), (n,) [N m]"},
    {"Disturbance", "sine_frequency", "angular frequency ω_i of the sine torque sin(ω_i t), in "
                                      "rad/s, not Hz (ω = 2π f), (n,) [rad/s]"},
    {"Disturbance", "step", "step torque, applied from step_time on, (n,) [N m]"},
    {"Disturbance", "step_time", "time the step torque starts [s]"},
    {"Disturbance", "random_std", "stationary standard deviation of the band-limited Gaussian "
                                  "torque (first-order filtered white noise), 0 is off, "
                                  "(n,) [N m]"},
    {"Disturbance", "random_bandwidth", "corner frequency f_c of the random torque's "
                                        "first-order filter, in Hz, not rad/s (its correlation "
                                        "at a lag h is exp(-2π f_c h)) [Hz]"},

    // RobotArmConfig (neurocore._robot)
    {"RobotArmConfig", "nu", "ν_i: viscous friction per unlocked joint, in joint_names() "
                             "order; empty is zero, (n,) [N m s/rad]"},
    {"RobotArmConfig", "kappa", "κ_i: Coulomb friction per unlocked joint; empty is zero, "
                                "(n,) [N m]"},
    {"RobotArmConfig", "friction_model", "FrictionModel of the Coulomb term: sign, κ sgn(q'), "
                                         "or smooth, κ tanh(q'/ε)"},
    {"RobotArmConfig", "friction_epsilon", "ε of the smooth friction model κ tanh(q'/ε) "
                                           "[rad/s]"},
    {"RobotArmConfig", "payload_mass", "point payload at payload_offset in payload_frame; 0 "
                                       "is none [kg]"},
    {"RobotArmConfig", "payload_frame", "name of the URDF link or frame the payload is fixed "
                                        "to; empty: the child link of the last joint"},
    {"RobotArmConfig", "payload_offset", "the payload's position in payload_frame, (3,) [m]"},
    {"RobotArmConfig", "locked_joints", "names of the joints held at 0 and removed from q "
                                        "(a gripper's fingers, say)"},
    {"RobotArmConfig", "dynamics", "RobotDynamics of step and forward_dynamics: automatic "
                                   "(neurocore's serial-chain articulated-body algorithm when "
                                   "the robot is a serial chain, else Pinocchio's) or pinocchio "
                                   "(pinocchio.aba always, the reference)"},

    // MujocoArmConfig (neurocore._mujoco)
    {"MujocoArmConfig", "timestep", "MuJoCo's opt.timestep h; step(dt) runs dt/h MuJoCo steps, "
                                    "so dt must be a whole multiple; 0 keeps the model's [s]"},
    {"MujocoArmConfig", "integrator", "MujocoIntegrator: rk4 (default), euler, implicit, "
                                      "implicitfast, or model (the model's <option>)"},
    {"MujocoArmConfig", "contact", "flag: False disables contact forces (mjDSBL_CONTACT)"},
    {"MujocoArmConfig", "joint_limits", "flag: False stops enforcing joint ranges "
                                        "(mjDSBL_LIMIT)"},
    {"MujocoArmConfig", "friction_loss", "flag: False drops the joints' dry friction "
                                         "(mjDSBL_FRICTIONLOSS)"},
    {"MujocoArmConfig", "locked_joints", "names of the joints removed before compiling, their "
                                         "bodies welded at the reference pose"},
};
// clang-format on

// The doc of type.field, or nullptr when the table has none.
inline const char* field_doc(const std::string& type, const char* field) {
  for (const FieldDoc& d : kFieldDocs)
    if (type == d.type && std::strcmp(field, d.field) == 0) return d.doc;
  return nullptr;
}

// Sets the table's docs on the properties cls already has (read-only properties bound
// without value_type(), as the references' parameters are).
inline void document_fields(const pybind11::handle& cls, const std::string& type) {
  for (const FieldDoc& d : kFieldDocs) {
    if (type != d.type || !pybind11::hasattr(cls, d.field)) continue;
    pybind11::object property = cls.attr(d.field);
    if (pybind11::isinstance(property, pybind11::module_::import("builtins").attr("property")))
      property.attr("__doc__") = d.doc;
  }
}

}  // namespace neurocore::bind
