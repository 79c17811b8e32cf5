#include "prismbot/common/ros_params.h"

#include <ros/console.h>
#include <ros/param.h>

#include <cmath>
#include <sstream>

namespace prismbot {
namespace ros_util {

void ParamReader::fail(const std::string& name, const std::string& why) const {
  throw ParameterError("parameter " + nh_.resolveName(name) + ": " + why);
}

double ParamReader::getDouble(const std::string& name, double fallback, double min,
                              double max) const {
  if (!nh_.hasParam(name)) return fallback;
  double v = 0.0;
  if (!nh_.getParam(name, v)) {
    int i = 0;
    if (!nh_.getParam(name, i)) fail(name, "expected a number");
    v = i;
  }
  if (!std::isfinite(v) || v < min || v > max) {
    std::ostringstream s;
    s << "must be in [" << min << ", " << max << "], got " << v;
    fail(name, s.str());
  }
  return v;
}

int ParamReader::getInt(const std::string& name, int fallback, int min, int max) const {
  if (!nh_.hasParam(name)) return fallback;
  int v = 0;
  if (!nh_.getParam(name, v)) fail(name, "expected a whole number");
  if (v < min || v > max) {
    fail(name, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                   std::to_string(v));
  }
  return v;
}

bool ParamReader::getBool(const std::string& name, bool fallback) const {
  if (!nh_.hasParam(name)) return fallback;
  bool v = false;
  if (!nh_.getParam(name, v)) fail(name, "expected true or false");
  return v;
}

std::vector<double> ParamReader::getDoubles(const std::string& name,
                                            const std::vector<double>& fallback, double min,
                                            double max) const {
  if (!nh_.hasParam(name)) return fallback;
  XmlRpc::XmlRpcValue v;
  nh_.getParam(name, v);
  if (v.getType() != XmlRpc::XmlRpcValue::TypeArray) fail(name, "expected a list of numbers");
  std::vector<double> out;
  for (int i = 0; i < v.size(); ++i) {
    double x = 0.0;
    if (v[i].getType() == XmlRpc::XmlRpcValue::TypeDouble) {
      x = static_cast<double>(v[i]);
    } else if (v[i].getType() == XmlRpc::XmlRpcValue::TypeInt) {
      x = static_cast<int>(v[i]);
    } else {
      fail(name, "element " + std::to_string(i) + " is not a number");
    }
    if (!std::isfinite(x) || x < min || x > max) {
      std::ostringstream s;
      s << "element " << i << " must be in [" << min << ", " << max << "], got " << x;
      fail(name, s.str());
    }
    out.push_back(x);
  }
  return out;
}

std::string ParamReader::getString(const std::string& name, const std::string& fallback) const {
  if (!nh_.hasParam(name)) return fallback;
  std::string v;
  if (!nh_.getParam(name, v)) fail(name, "expected a string");
  return v;
}

const ParamTable& ParamReader::table() const {
  if (table_ == nullptr) throw std::logic_error("ParamReader: no parameter table given");
  return *table_;
}

double ParamReader::number(const std::string& name) const {
  const ParamSpec& s = table().at(name);
  return getDouble(name, std::get<double>(s.fallback), s.min, s.max);
}

int ParamReader::whole(const std::string& name) const {
  const ParamSpec& s = table().at(name);
  return getInt(name, std::get<int>(s.fallback), static_cast<int>(s.min), static_cast<int>(s.max));
}

bool ParamReader::flag(const std::string& name) const {
  return getBool(name, std::get<bool>(table().at(name).fallback));
}

std::string ParamReader::text(const std::string& name) const {
  return getString(name, std::get<std::string>(table().at(name).fallback));
}

std::vector<double> ParamReader::numbers(const std::string& name) const {
  const ParamSpec& s = table().at(name);
  return getDoubles(name, std::get<std::vector<double>>(s.fallback), s.min, s.max);
}

std::vector<std::string> ParamReader::unknown() const {
  std::vector<std::string> all, out;
  if (!ros::param::getParamNames(all)) return out;
  const std::string prefix = nh_.getNamespace() + "/";
  for (const std::string& full : all) {
    if (full.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string name = full.substr(prefix.size());
    if (!table().known(name)) out.push_back(table().unknownMessage(name));
  }
  return out;
}

std::string robotNameFromNamespace(const std::string& ns) {
  std::string s = ns;
  while (!s.empty() && s.back() == '/') s.pop_back();
  const std::size_t slash = s.rfind('/');
  s = slash == std::string::npos ? s : s.substr(slash + 1);
  return s.empty() ? "prismbot" : s;
}

Logger rosLogger(const std::string& name) {
  return [name](LogLevel level, const std::string& text) {
    switch (level) {
      case LogLevel::Debug:
        ROS_DEBUG_STREAM_NAMED(name, text);
        break;
      case LogLevel::Info:
        ROS_INFO_STREAM_NAMED(name, text);
        break;
      case LogLevel::Warn:
        ROS_WARN_STREAM_NAMED(name, text);
        break;
      case LogLevel::Error:
        ROS_ERROR_STREAM_NAMED(name, text);
        break;
    }
  };
}

}  // namespace ros_util
}  // namespace prismbot
