// The one command-line parser of the programs (src/programs/): each option
// declared with what it takes, -h/--help printing the program's usage, and
// every mistake an std::invalid_argument that names it: an unknown option
// ("unknown option '--sed' (did you mean --seed?)"), a missing value ("--out
// needs a value"), a value that is not a number of the range it must be in.
#pragma once

#include <functional>
#include <iosfwd>
#include <map>
#include <string>
#include <vector>

namespace prismbot {

class CommandLine {
 public:
  explicit CommandLine(std::string usage) : usage_(std::move(usage)) {}
  // --name VALUE: take(VALUE). Several names (aliases) may share one take.
  CommandLine& option(const std::string& name, std::function<void(const std::string&)> take);
  // --name VALUE into `field` as given (a file, a name).
  CommandLine& option(const std::string& name, std::string& field);
  // --name V1 ... Vcount: take({V1, ..., Vcount}).
  CommandLine& values(const std::string& name, int count,
                      std::function<void(const std::vector<std::string>&)> take);
  // --name, no value.
  CommandLine& flag(const std::string& name, std::function<void()> take);
  // Words that are not options, in order (none allowed unless set).
  CommandLine& positional(std::function<void(const std::string&)> take);
  // False after printing the usage for -h or --help (the program exits 0).
  bool parse(int argc, char** argv, std::ostream& help_out);
  bool parse(int argc, char** argv);  // help to std::cout
  const std::string& usage() const { return usage_; }

 private:
  std::string nearest(const std::string& unknown) const;
  std::string usage_;
  std::map<std::string, std::pair<int, std::function<void(const std::vector<std::string>&)>>>
      options_;
  std::map<std::string, std::function<void()>> flags_;
  std::function<void(const std::string&)> positional_;
};

// A whole number in [min, max] ("2.7" or "-1" for a count is an error, not 2
// or 2^64 - 1); the message names the option.
long long wholeNumber(const std::string& option, const std::string& text, long long min,
                      long long max);
// A finite number in [min, max].
double realNumber(const std::string& option, const std::string& text, double min, double max);
// Comma-separated finite numbers ("0,10000,20000").
std::vector<double> numberList(const std::string& option, const std::string& text);

}  // namespace prismbot
