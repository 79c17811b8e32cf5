// Reading a nodelet's parameters once, in onInit, into a plain struct: every
// value is checked and a bad one throws with the parameter's full name and why.
#pragma once

#include <ros/node_handle.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "prismbot/common/logging.h"
#include "prismbot/common/param_table.h"

namespace prismbot {
namespace ros_util {

class ParameterError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class ParamReader {
 public:
  // The whole namespace is read from the master at once, here: a nodelet's
  // thirty parameters cost one round trip, not two each (30 ms a robot on a
  // loaded machine, which a respawned radio manager's last robot waited for).
  explicit ParamReader(const ros::NodeHandle& private_nh);
  // Defaults and ranges from the nodelet's table (common/param_table.h).
  ParamReader(const ros::NodeHandle& private_nh, const ParamTable& table);

  // The table's parameter: its default when unset, its range checked.
  double number(const std::string& name) const;
  int whole(const std::string& name) const;
  bool flag(const std::string& name) const;
  std::string text(const std::string& name) const;
  std::vector<double> numbers(const std::string& name) const;
  // The private parameters the table does not know (typos), each named with
  // the nearest known one: "unknown parameter 'comand_timeout' (did you mean ...)".
  std::vector<std::string> unknown() const;

  double getDouble(const std::string& name, double fallback, double min, double max) const;
  int getInt(const std::string& name, int fallback, int min, int max) const;
  bool getBool(const std::string& name, bool fallback) const;
  // A list of numbers, each in [min, max].
  std::vector<double> getDoubles(const std::string& name, const std::vector<double>& fallback,
                                 double min, double max) const;
  std::string getString(const std::string& name, const std::string& fallback) const;

  [[noreturn]] void fail(const std::string& name, const std::string& why) const;

 private:
  const ParamTable& table() const;
  // The value of `name` (a relative name, "a/b" for nested) in the snapshot.
  const XmlRpc::XmlRpcValue* find(const std::string& name) const;

  ros::NodeHandle nh_;
  const ParamTable* table_ = nullptr;
  XmlRpc::XmlRpcValue snapshot_;  // the namespace as one struct (invalid when empty)
};

// The namespace's last component ("/lab/prismbot" -> "prismbot"), for frame names.
std::string robotNameFromNamespace(const std::string& ns);

// Forwards a core's log lines to rosconsole under the given logger name.
Logger rosLogger(const std::string& name);

}  // namespace ros_util
}  // namespace prismbot
