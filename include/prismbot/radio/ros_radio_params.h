// The radio driver's parameters read from rosparam and validated: what the
// nodelet runs with, and what a manager's zeros first (zeros_first.h) send by.
#pragma once

#include <ros/node_handle.h>

#include "prismbot/radio/radio_params.h"

namespace prismbot {
namespace radio {

// The parameters in `pnh` (the nodelet's private namespace), the robot file's
// motor outputs and firmware among them. A bad one throws
// ros_util::ParameterError naming it; an unknown one is warned about
// (warn_unknown), with the nearest known name.
RadioNodeletParams readRadioParams(const ros::NodeHandle& pnh, bool warn_unknown = true);

}  // namespace radio
}  // namespace prismbot
