// Files a test writes into its own temporary folder (gtest's TempDir), and
// the YamlError a loader raises for one: the helpers the file-format tests share.
#pragma once

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "prismbot/common/yaml_fields.h"

namespace test_files {

// The path of `name` in the test's temporary folder, holding `text`.
inline std::string write(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream out(path);
  out << text;
  out.close();
  if (!out) ADD_FAILURE() << "cannot write " << path;
  return path;
}

// What load(path) says of `text` written as `name`: the YamlError's message, or "".
template <class Load>
std::string yamlErrorOf(const std::string& name, const std::string& text, Load load) {
  const std::string path = write(name, text);
  try {
    load(path);
  } catch (const prismbot::YamlError& e) {
    return e.what();
  }
  return "";
}

// s with the first occurrence of `from` replaced by `to`.
inline std::string replaced(std::string s, const std::string& from, const std::string& to) {
  s.replace(s.find(from), from.size(), to);
  return s;
}

}  // namespace test_files
