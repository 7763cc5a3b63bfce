#include "neurocore/status.hpp"

namespace neurocore {

const char* status_name(Status flag) noexcept {
  switch (flag) {
    case Status::ok:
      return "ok";
    case Status::torque_limited:
      return "torque_limited";
    case Status::measurement_fault:
      return "measurement_fault";
    case Status::identifier_fault:
      return "identifier_fault";
    case Status::plant_fault:
      return "plant_fault";
    case Status::fault_timeout:
      return "fault_timeout";
  }
  return "combined";
}

}  // namespace neurocore
