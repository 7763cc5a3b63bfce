// Status values returned by every per-tick call. Flags combine: one tick can both clip the
// torque and reject a measurement.
#pragma once

#include <cstdint>

namespace neurocore {

enum class Status : std::uint8_t {
  ok = 0,
  torque_limited = 1u << 0,     // the torque was clipped to the configured per-joint limits
  measurement_fault = 1u << 1,  // non-finite or out-of-bound input: safe torque, learning frozen
  // identifier state would leave its bounds (update rejected), or the control law gave a
  // non-finite torque (the fallback torque is commanded instead)
  identifier_fault = 1u << 2,
  plant_fault = 1u << 3,  // plant step refused (non-finite result or bad dt): state kept
  // latched: faults lasted past SafetyConfig::max_hold_ticks, the safe torque is commanded until
  // recovery_ticks consecutive valid ticks (or reset())
  fault_timeout = 1u << 4,
};

constexpr Status operator|(Status a, Status b) noexcept {
  return static_cast<Status>(static_cast<std::uint8_t>(a) | static_cast<std::uint8_t>(b));
}
constexpr Status& operator|=(Status& a, Status b) noexcept {
  return a = a | b;
}
constexpr bool has(Status s, Status flag) noexcept {
  return (static_cast<std::uint8_t>(s) & static_cast<std::uint8_t>(flag)) != 0;
}
// Faults are the flags that mean "the output is a fallback"; torque_limited is not one (the
// output is the law's torque, clipped), though an adaptive law stops adapting on it too
// (SlotineLiControllerT: the torque applied is not the one it computed).
constexpr bool is_fault(Status s) noexcept {
  return has(s, Status::measurement_fault) || has(s, Status::identifier_fault) ||
         has(s, Status::plant_fault) || has(s, Status::fault_timeout);
}

constexpr int kStatusFlagCount = 5;

// Name of one flag ("ok" for Status::ok), for logs and reports.
const char* status_name(Status flag) noexcept;

}  // namespace neurocore
