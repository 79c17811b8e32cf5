#include "prismbot/common/yaml_fields.h"

#include <cmath>
#include <sstream>

#include "prismbot/common/param_table.h"

namespace prismbot {

YamlField::YamlField(YAML::Node node, std::string file, std::string path)
    : YamlField(std::move(node), std::move(file), std::move(path), std::make_shared<Asked>()) {}

YamlField::YamlField(YAML::Node node, std::string file, std::string path,
                     std::shared_ptr<Asked> asked)
    : node_(std::move(node)),
      file_(std::move(file)),
      path_(std::move(path)),
      asked_(std::move(asked)) {}

void YamlField::rejectUnknownKeys() const { rejectUnknownKeysBelow(node_, path_); }

void YamlField::rejectUnknownKeysBelow(const YAML::Node& node, const std::string& path) const {
  if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      rejectUnknownKeysBelow(node[i], path + "[" + std::to_string(i) + "]");
    }
    return;
  }
  if (!node.IsMap()) return;
  const auto asked = asked_->find(path);
  if (asked == asked_->end()) return;  // read as a whole, or not read: not ours to judge
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string child = path.empty() ? key : path + "." + key;
    if (!asked->second.count(key)) {
      const std::string near =
          nearestName(key, std::vector<std::string>(asked->second.begin(), asked->second.end()));
      YamlField(node, file_, child, asked_)
          .fail("unknown key" + (near.empty() ? std::string(" (nothing here is read by that name)")
                                              : " (did you mean '" + near + "'?)"));
    }
    rejectUnknownKeysBelow(kv.second, child);
  }
}

YamlField YamlField::loadFile(const std::string& file) {
  try {
    return YamlField(YAML::LoadFile(file), file);
  } catch (const YAML::BadFile&) {
    throw YamlError(file + ": cannot open the file");
  } catch (const YAML::Exception& e) {
    throw YamlError(file + ": not valid YAML: " + e.what());
  }
}

void YamlField::fail(const std::string& why) const {
  throw YamlError(file_ + ": " + (path_.empty() ? std::string("(top level)") : path_) + ": " + why);
}

bool YamlField::has(const std::string& key) const {
  ask(key);
  return node_.IsMap() && node_[key].IsDefined() && !node_[key].IsNull();
}

YamlField YamlField::operator[](const std::string& key) const {
  const std::string child = path_.empty() ? key : path_ + "." + key;
  if (!node_.IsMap()) fail("expected a mapping holding '" + key + "'");
  ask(key);
  YAML::Node n = node_[key];
  if (!n.IsDefined() || n.IsNull()) YamlField(node_, file_, child, asked_).fail("missing");
  return YamlField(n, file_, child, asked_);
}

YamlField YamlField::at(std::size_t index) const {
  if (!node_.IsSequence()) fail("expected a list");
  if (index >= node_.size()) fail("has no entry " + std::to_string(index));
  return YamlField(node_[index], file_, path_ + "[" + std::to_string(index) + "]", asked_);
}

std::size_t YamlField::size() const {
  if (!node_.IsSequence()) fail("expected a list");
  return node_.size();
}

double YamlField::asDouble() const {
  if (!node_.IsScalar()) fail("expected a number");
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    fail("expected a number, got '" + node_.Scalar() + "'");
  }
  if (!std::isfinite(v)) fail("must be finite, got " + node_.Scalar());
  return v;
}

double YamlField::asDouble(double min, double max) const {
  const double v = asDouble();
  if (v < min || v > max) {
    std::ostringstream s;
    s << "must be in [" << min << ", " << max << "], got " << v;
    fail(s.str());
  }
  return v;
}

bool YamlField::asBool() const {
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    fail("expected true or false");
  }
}

long YamlField::asInt(long min, long max) const {
  long v = 0;
  try {
    v = node_.as<long>();
  } catch (const YAML::Exception&) {
    fail("expected a whole number");
  }
  if (v < min || v > max) {
    fail("must be in [" + std::to_string(min) + ", " + std::to_string(max) + "], got " +
         std::to_string(v));
  }
  return v;
}

std::string YamlField::asString() const {
  if (!node_.IsScalar()) fail("expected a string");
  return node_.Scalar();
}

std::vector<double> YamlField::asDoubles() const {
  std::vector<double> out(size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = at(i).asDouble();
  return out;
}

Eigen::Vector3d YamlField::asVector3() const {
  const std::vector<double> v = asDoubles();
  if (v.size() != 3) fail("expected 3 numbers [dx, dy, dyaw], got " + std::to_string(v.size()));
  return Eigen::Vector3d(v[0], v[1], v[2]);
}

double YamlField::getDouble(const std::string& key, double fallback, double min, double max) const {
  return has(key) ? (*this)[key].asDouble(min, max) : fallback;
}

bool YamlField::getBool(const std::string& key, bool fallback) const {
  return has(key) ? (*this)[key].asBool() : fallback;
}

}  // namespace prismbot
