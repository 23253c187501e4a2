// FlagParser: the command-line grammar of the project's tools.
//
//   tool COMMAND [POSITIONAL...] [--flag VALUE | --flag=VALUE | --switch]...
//
// Flags are declared up front with their help text, so that --help is
// complete and an unknown or misspelt flag is an error, never ignored.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "clawplan/status.h"

namespace clawplan::cli {

class FlagParser {
 public:
  // A flag that takes a value; `repeatable` flags keep every occurrence.
  void AddValue(const std::string& name, const std::string& value_name, const std::string& help,
                bool repeatable = false);
  // A flag without a value (present or not).
  void AddSwitch(const std::string& name, const std::string& help);

  // Parses argv-style arguments (without the program and command names).
  // INVALID_ARGUMENT naming the flag for an unknown flag, a missing value,
  // a value given to a switch, or a non-repeatable flag given twice.
  Status Parse(const std::vector<std::string>& args);

  const std::vector<std::string>& positional() const { return positional_; }
  bool Has(const std::string& name) const { return values_.count(name) > 0; }
  // The (last) value of a value flag, if given.
  std::optional<std::string> Get(const std::string& name) const;
  // Every value of a repeatable flag, in order.
  std::vector<std::string> GetAll(const std::string& name) const;

  // One line per flag: "  --name VALUE   help".
  std::string Help() const;

 private:
  struct Spec {
    std::string value_name;  // empty for a switch
    std::string help;
    bool repeatable = false;
  };
  std::vector<std::string> order_;
  std::map<std::string, Spec> specs_;
  std::map<std::string, std::vector<std::string>> values_;
  std::vector<std::string> positional_;
};

}  // namespace clawplan::cli
