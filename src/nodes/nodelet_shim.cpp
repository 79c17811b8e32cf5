// A standalone node that is exactly the nodelet (image_pipeline style): it loads
// PRISMBOT_NODELET_TYPE into this process, so node and nodelet cannot drift.
#include <nodelet/loader.h>
#include <ros/ros.h>

int main(int argc, char** argv) {
  ros::init(argc, argv, PRISMBOT_NODE_NAME);
  nodelet::Loader loader(false);
  nodelet::M_string remappings(ros::names::getRemappings());
  nodelet::V_string args(argv + 1, argv + argc);
  if (!loader.load(ros::this_node::getName(), PRISMBOT_NODELET_TYPE, remappings, args)) {
    ROS_FATAL("could not start %s (see the error above)", PRISMBOT_NODELET_TYPE);
    return 1;
  }
  ros::spin();
  return 0;
}
