// Umbrella header: everything neurocore offers.
#pragma once

#include "neurocore/baseline_controllers.hpp"
#include "neurocore/config_error.hpp"
#include "neurocore/controllers.hpp"
#include "neurocore/dnn_identifier.hpp"
#include "neurocore/friction.hpp"
#include "neurocore/integrator.hpp"
#include "neurocore/nominal_model.hpp"
#include "neurocore/pid_gravity.hpp"
#include "neurocore/plant.hpp"
#include "neurocore/reference.hpp"
#include "neurocore/riccati.hpp"
#if defined(__linux__)
#include "neurocore/rt_loop.hpp"  // Linux only: clock_nanosleep, SCHED_FIFO, mlockall
#endif
#include "neurocore/simulator.hpp"
#include "neurocore/status.hpp"
#include "neurocore/two_link_arm.hpp"
#include "neurocore/vector_env.hpp"
#include "neurocore/version.hpp"
