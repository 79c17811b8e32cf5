#include "prismbot/common/ros_senses.h"

#include <sensor_msgs/BatteryState.h>
#include <sensor_msgs/Imu.h>

#include <cmath>
#include <limits>

#include "prismbot/LogValues.h"

namespace prismbot {
namespace ros_util {
namespace {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kGravity = 9.80665;  // m/s^2 per g (the firmware's acc.* unit)

bool has(const LogSample& s, const char* group) {
  const std::string prefix = std::string(group) + ".";
  for (const auto& kv : s.values) {
    if (kv.first.compare(0, prefix.size(), prefix) == 0) return true;
  }
  return false;
}

double value(const LogSample& s, const std::string& name) {
  const auto it = s.values.find(name);
  return it == s.values.end() ? 0.0 : it->second;
}

}  // namespace

SensePublisher::SensePublisher(ros::NodeHandle& nh, std::string frame_id)
    : frame_id_(std::move(frame_id)),
      log_(nh.advertise<LogValues>("log", 100)),
      imu_(nh.advertise<sensor_msgs::Imu>("imu", 100)),
      battery_(nh.advertise<sensor_msgs::BatteryState>("battery", 10)) {}

void SensePublisher::publish(const LogSample& s, const ros::Time& stamp) {
  LogValues m;
  m.header.stamp = stamp;
  m.header.frame_id = frame_id_;
  m.block = s.block;
  m.tick_ms = s.tick_ms;
  for (const auto& kv : s.values) {
    m.names.push_back(kv.first);
    m.values.push_back(kv.second);
  }
  log_.publish(m);
  if (has(s, "gyro") || has(s, "acc")) {
    sensor_msgs::Imu imu;
    imu.header = m.header;
    imu.orientation_covariance[0] = -1;  // the firmware's attitude is not logged here
    imu.angular_velocity.x = kDegToRad * value(s, "gyro.x");
    imu.angular_velocity.y = kDegToRad * value(s, "gyro.y");
    imu.angular_velocity.z = kDegToRad * value(s, "gyro.z");
    imu.linear_acceleration.x = kGravity * value(s, "acc.x");
    imu.linear_acceleration.y = kGravity * value(s, "acc.y");
    imu.linear_acceleration.z = kGravity * value(s, "acc.z");
    if (!has(s, "gyro")) imu.angular_velocity_covariance[0] = -1;
    if (!has(s, "acc")) imu.linear_acceleration_covariance[0] = -1;
    imu_.publish(imu);
  }
  if (s.values.count("pm.vbat")) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    sensor_msgs::BatteryState b;
    b.header = m.header;
    b.voltage = static_cast<float>(value(s, "pm.vbat"));
    b.current = b.charge = b.capacity = b.design_capacity = b.percentage = nan;
    b.power_supply_status = sensor_msgs::BatteryState::POWER_SUPPLY_STATUS_UNKNOWN;
    b.power_supply_health = sensor_msgs::BatteryState::POWER_SUPPLY_HEALTH_UNKNOWN;
    b.power_supply_technology = sensor_msgs::BatteryState::POWER_SUPPLY_TECHNOLOGY_LIPO;
    b.present = true;
    battery_.publish(b);
  }
}

}  // namespace ros_util
}  // namespace prismbot
