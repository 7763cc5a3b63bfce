// Umbrella header: everything neurocore offers.
#pragma once

#include "neurocore/config_error.hpp"
#include "neurocore/controllers.hpp"
#include "neurocore/dnn_identifier.hpp"
#include "neurocore/reference.hpp"
#include "neurocore/riccati.hpp"
#include "neurocore/simulator.hpp"
#include "neurocore/status.hpp"
#include "neurocore/two_link_arm.hpp"
#include "neurocore/version.hpp"
