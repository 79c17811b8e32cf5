#include "prismbot/common/ros_params.h"

#include <ros/console.h>
#include <ros/param.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace prismbot {
namespace ros_util {

namespace {

using XmlRpc::XmlRpcValue;

// Every leaf below `v` as its name relative to the namespace ("a/b").
void leafNames(const XmlRpcValue& v, const std::string& prefix, std::vector<std::string>& out) {
  if (v.getType() != XmlRpcValue::TypeStruct) {
    out.push_back(prefix);
    return;
  }
  for (auto it = v.begin(); it != v.end(); ++it) {
    leafNames(it->second, prefix.empty() ? it->first : prefix + "/" + it->first, out);
  }
}

}  // namespace

ParamReader::ParamReader(const ros::NodeHandle& private_nh) : nh_(private_nh) {
  if (!nh_.getParam(nh_.getNamespace(), snapshot_)) snapshot_ = XmlRpcValue();
}

ParamReader::ParamReader(const ros::NodeHandle& private_nh, const ParamTable& table)
    : ParamReader(private_nh) {
  table_ = &table;
}

const XmlRpcValue* ParamReader::find(const std::string& name) const {
  const XmlRpcValue* v = &snapshot_;
  std::size_t start = 0;
  while (start <= name.size()) {
    const std::size_t slash = std::min(name.find('/', start), name.size());
    const std::string key = name.substr(start, slash - start);
    if (v->getType() != XmlRpcValue::TypeStruct || !v->hasMember(key)) return nullptr;
    v = &(*const_cast<XmlRpcValue*>(v))[key];  // XmlRpcValue has no const operator[]
    start = slash + 1;
  }
  return v;
}

void ParamReader::fail(const std::string& name, const std::string& why) const {
  throw ParameterError("parameter " + nh_.resolveName(name) + ": " + why);
}

// The conversions are roscpp's getParam's: an int for a double, a double
// rounded for an int, nothing else.
double ParamReader::getDouble(const std::string& name, double fallback, double min,
                              double max) const {
  const XmlRpcValue* p = find(name);
  if (p == nullptr) return fallback;
  XmlRpcValue x = *p;
  double v = 0.0;
  if (x.getType() == XmlRpcValue::TypeDouble) {
    v = static_cast<double>(x);
  } else if (x.getType() == XmlRpcValue::TypeInt) {
    v = static_cast<int>(x);
  } else {
    fail(name, "expected a number");
  }
  if (!std::isfinite(v) || v < min || v > max) {
    std::ostringstream s;
    s << "must be in [" << min << ", " << max << "], got " << v;
    fail(name, s.str());
  }
  return v;
}

int ParamReader::getInt(const std::string& name, int fallback, int min, int max) const {
  const XmlRpcValue* p = find(name);
  if (p == nullptr) return fallback;
  XmlRpcValue x = *p;
  int v = 0;
  if (x.getType() == XmlRpcValue::TypeInt) {
    v = static_cast<int>(x);
  } else if (x.getType() == XmlRpcValue::TypeDouble && std::isfinite(static_cast<double>(x)) &&
             std::abs(static_cast<double>(x)) < 2e9) {
    v = static_cast<int>(std::lround(static_cast<double>(x)));
  } else {
    fail(name, "expected a whole number");
  }
  if (v < min || v > max) {
    fail(name, "must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
                   std::to_string(v));
  }
  return v;
}

bool ParamReader::getBool(const std::string& name, bool fallback) const {
  const XmlRpcValue* p = find(name);
  if (p == nullptr) return fallback;
  XmlRpcValue x = *p;
  if (x.getType() != XmlRpcValue::TypeBoolean) fail(name, "expected true or false");
  return static_cast<bool>(x);
}

std::vector<double> ParamReader::getDoubles(const std::string& name,
                                            const std::vector<double>& fallback, double min,
                                            double max) const {
  const XmlRpcValue* p = find(name);
  if (p == nullptr) return fallback;
  XmlRpcValue v = *p;
  if (v.getType() != XmlRpcValue::TypeArray) fail(name, "expected a list of numbers");
  std::vector<double> out;
  for (int i = 0; i < v.size(); ++i) {
    double x = 0.0;
    if (v[i].getType() == XmlRpcValue::TypeDouble) {
      x = static_cast<double>(v[i]);
    } else if (v[i].getType() == XmlRpcValue::TypeInt) {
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
  const XmlRpcValue* p = find(name);
  if (p == nullptr) return fallback;
  XmlRpcValue x = *p;
  if (x.getType() != XmlRpcValue::TypeString) fail(name, "expected a string");
  return static_cast<std::string>(x);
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
  std::vector<std::string> names, out;
  if (snapshot_.getType() == XmlRpcValue::TypeStruct) leafNames(snapshot_, "", names);
  for (const std::string& name : names) {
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
