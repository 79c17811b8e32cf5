// What a user retunes on a running controller (dynamic_reconfigure): the
// differential drive's gains under <controller>/diff_drive and the MDP's cost
// weights under <controller>/mdp, each a server only for the strategy that
// runs. The servers start from the values the controller runs with (its own
// parameters, not cfg/*.cfg's defaults); a change that fails the strategy's
// validation is refused with a message naming it, and the running values are
// published back. The next decision uses a change: the next command for the
// diff drive, the next solve for the MDP.
#pragma once

#include <dynamic_reconfigure/server.h>
#include <prismbot/DiffDriveConfig.h>
#include <prismbot/MdpConfig.h>
#include <ros/ros.h>

#include <boost/thread/recursive_mutex.hpp>
#include <memory>
#include <mutex>

#include "prismbot/control/diff_drive.h"
#include "prismbot/control/mdp_strategy.h"

namespace prismbot {
namespace control {

class LiveTuning {
 public:
  // controller_mutex: held while the diff drive's gains change (its decide()
  // runs under it). Either strategy may be null (not running).
  LiveTuning(const ros::NodeHandle& pnh, std::mutex& controller_mutex,
             DiffDriveStrategy* diff_drive, MdpStrategy* mdp);

 private:
  void onDiffDrive(prismbot::DiffDriveConfig& config, uint32_t level);
  void onMdp(prismbot::MdpConfig& config, uint32_t level);

  std::mutex& controller_mutex_;
  DiffDriveStrategy* diff_drive_;
  MdpStrategy* mdp_;
  boost::recursive_mutex diff_drive_lock_, mdp_lock_;  // the servers' own
  std::unique_ptr<dynamic_reconfigure::Server<prismbot::DiffDriveConfig>> diff_drive_server_;
  std::unique_ptr<dynamic_reconfigure::Server<prismbot::MdpConfig>> mdp_server_;
};

}  // namespace control
}  // namespace prismbot
