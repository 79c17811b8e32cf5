#include "prismbot/common/param_table.h"

#include <algorithm>
#include <sstream>
#include <stdexcept>

namespace prismbot {

ParamTable::ParamTable(std::string owner, std::vector<ParamSpec> specs,
                       std::vector<std::string> open_namespaces)
    : owner_(std::move(owner)), specs_(std::move(specs)), open_(std::move(open_namespaces)) {}

const ParamSpec& ParamTable::at(const std::string& name) const {
  for (const ParamSpec& s : specs_) {
    if (s.name == name) return s;
  }
  throw std::logic_error(owner_ + ": parameter '" + name + "' is not in its table");
}

bool ParamTable::known(const std::string& name) const {
  for (const ParamSpec& s : specs_) {
    if (s.name == name) return true;
  }
  for (const std::string& ns : open_) {
    if (name.compare(0, ns.size() + 1, ns + "/") == 0) return true;
  }
  return false;
}

std::string ParamTable::unknownMessage(const std::string& name) const {
  std::vector<std::string> names;
  for (const ParamSpec& s : specs_) names.push_back(s.name);
  const std::string near = nearestName(name, names);
  return "unknown parameter '" + name + "'" +
         (near.empty() ? std::string(" (none of ") + owner_ + "'s)"
                       : " (did you mean '" + near + "'?)");
}

namespace {

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string nearestName(const std::string& name, const std::vector<std::string>& known) {
  std::string best;
  // Close enough to be a typo: at most a third of the name's letters differ.
  std::size_t best_distance = std::max<std::size_t>(2, name.size() / 3) + 1;
  for (const std::string& k : known) {
    const std::size_t d = editDistance(name, k);
    if (d < best_distance) {
      best_distance = d;
      best = k;
    }
  }
  return best;
}

std::string toString(const ParamValue& value) {
  std::ostringstream s;
  if (const bool* b = std::get_if<bool>(&value)) {
    s << (*b ? "true" : "false");
  } else if (const int* i = std::get_if<int>(&value)) {
    s << *i;
  } else if (const double* d = std::get_if<double>(&value)) {
    s << *d;
  } else if (const std::string* t = std::get_if<std::string>(&value)) {
    s << '"' << *t << '"';
  } else {
    const auto& list = std::get<std::vector<double>>(value);
    s << '[';
    for (std::size_t k = 0; k < list.size(); ++k) s << (k ? ", " : "") << list[k];
    s << ']';
  }
  return s.str();
}

}  // namespace prismbot
