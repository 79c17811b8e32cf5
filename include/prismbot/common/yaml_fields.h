// Reading YAML with errors that name the file and the field, so a bad plant,
// path or model file says exactly what is wrong with it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace prismbot {

class YamlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A YAML node together with where it came from ("file.yaml: noise.tau").
class YamlField {
 public:
  YamlField(YAML::Node node, std::string file, std::string path = "");

  static YamlField loadFile(const std::string& file);

  bool has(const std::string& key) const;
  YamlField operator[](const std::string& key) const;  // throws if missing
  YamlField at(std::size_t index) const;
  std::size_t size() const;

  double asDouble() const;  // finite, else throws
  double asDouble(double min, double max) const;
  bool asBool() const;
  long asInt(long min, long max) const;
  std::string asString() const;
  std::vector<double> asDoubles() const;
  // Three finite numbers, such as a step's [dx, dy, dyaw].
  Eigen::Vector3d asVector3() const;

  // Optional scalars: the default when the key is absent.
  double getDouble(const std::string& key, double fallback, double min, double max) const;
  bool getBool(const std::string& key, bool fallback) const;

  // Throws naming the first key that nothing asked for (has, [] or get*) in a
  // mapping whose other keys were read, with the nearest asked-for key: a typo
  // ("gian:") fails instead of leaving the default in force. Call it on a
  // file's root after reading everything. Mappings nobody looked into are not
  // checked.
  void rejectUnknownKeys() const;

  [[noreturn]] void fail(const std::string& why) const;
  const std::string& where() const { return path_; }
  const YAML::Node& node() const { return node_; }

 private:
  using Asked = std::map<std::string, std::set<std::string>>;  // mapping's path -> keys asked
  YamlField(YAML::Node node, std::string file, std::string path, std::shared_ptr<Asked> asked);
  void ask(const std::string& key) const { (*asked_)[path_].insert(key); }
  void rejectUnknownKeysBelow(const YAML::Node& node, const std::string& path) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
  std::shared_ptr<Asked> asked_;  // shared by a file's fields
};

}  // namespace prismbot
