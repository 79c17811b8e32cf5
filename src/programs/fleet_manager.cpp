// fleet_manager: a nodelet manager that loads its fleet's nodelets itself,
// from its private parameter `nodelets` (a list of {name, type}, written by
// scripts/fleet_launch). One process per machine or dongle instead of a
// `nodelet load` process (and a bond) per nodelet: a hundred loader processes
// starting at once overload a small machine until bonds break. It still
// serves load_nodelet/unload_nodelet like any manager. A nodelet that does
// not load (a bad parameter) stops it with the nodelet's name, and with it the
// launch (required). On SIGINT or SIGTERM it unloads every nodelet while ROS
// is still up, so their last words (zero motor commands) reach the wire.
// Zeros first: before it loads anything, it sends every robot of its radio
// nodelets one zero packet (radio/zeros_first.h), so a respawned manager
// reaches its last robot as soon as its first.
#include <nodelet/loader.h>
#include <ros/ros.h>

#include <string>
#include <vector>

#include "prismbot/common/ros_params.h"
#include "prismbot/radio/zeros_first.h"
#include "stop_signals.h"

namespace {

struct Entry {
  std::string name, type;
};

std::vector<Entry> readNodelets(const ros::NodeHandle& pnh) {
  XmlRpc::XmlRpcValue list;
  if (!pnh.getParam("nodelets", list) || list.getType() != XmlRpc::XmlRpcValue::TypeArray) {
    throw std::runtime_error(pnh.resolveName("nodelets") +
                             ": must be a list of {name, type} (scripts/fleet_launch writes it)");
  }
  std::vector<Entry> out;
  for (int i = 0; i < list.size(); ++i) {
    XmlRpc::XmlRpcValue& e = list[i];
    const std::string where = pnh.resolveName("nodelets") + "[" + std::to_string(i) + "]";
    if (e.getType() != XmlRpc::XmlRpcValue::TypeStruct || !e.hasMember("name") ||
        !e.hasMember("type") || e["name"].getType() != XmlRpc::XmlRpcValue::TypeString ||
        e["type"].getType() != XmlRpc::XmlRpcValue::TypeString) {
      throw std::runtime_error(where + ": must be {name: <resolved name>, type: <pkg/Type>}");
    }
    out.push_back(Entry{static_cast<std::string>(e["name"]), static_cast<std::string>(e["type"])});
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace prismbot::programs;
  ros::init(argc, argv, "fleet_manager", ros::init_options::NoSigintHandler);
  catchStopSignals();
  ros::NodeHandle pnh("~");
  std::vector<Entry> nodelets;
  try {
    nodelets = readNodelets(pnh);
  } catch (const std::exception& e) {
    ROS_FATAL("fleet_manager: %s", e.what());
    return 1;
  }
  std::vector<std::string> radios;
  for (const Entry& n : nodelets) {
    if (n.type == "prismbot/Radio") radios.push_back(n.name);
  }
  const std::string me = ros::this_node::getName();
  const prismbot::radio::ZerosSent zeros =
      prismbot::radio::sendZerosFirst(radios, prismbot::ros_util::rosLogger(me));
  if (zeros.robots > 0) {
    ROS_INFO("fleet_manager %s: zeros first to %d robots (%d acknowledged)", me.c_str(),
             zeros.robots, zeros.acked);
  }
  nodelet::Loader loader(true);  // also a manager others can load into
  ros::AsyncSpinner spinner(1);
  spinner.start();
  const nodelet::M_string no_remappings;
  const nodelet::V_string no_args;
  std::vector<std::string> loaded;
  for (const Entry& n : nodelets) {
    if (stopRequested()) break;
    if (!loader.load(n.name, n.type, no_remappings, no_args)) {
      ROS_FATAL("fleet_manager %s: could not load %s (%s); see its error above", me.c_str(),
                n.name.c_str(), n.type.c_str());
      unloadAndShutdown(loader, loaded);
      return 1;
    }
    loaded.push_back(n.name);
  }
  ROS_INFO("fleet_manager %s: %zu nodelets loaded", me.c_str(), loaded.size());
  waitForStop();
  unloadAndShutdown(loader, loaded);
  return 0;
}
