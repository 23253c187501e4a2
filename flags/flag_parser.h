// FlagParser: the command-line grammar of the project's tools.
//
//   tool COMMAND [POSITIONAL...] [--flag VALUE | --flag=VALUE | --switch]...
//
// Flags are declared up front with their help text, so that --help is
// complete and an unknown or misspelt flag is an error, never ignored.
//
// A value flag may also be bound to an environment variable (BindEnv): the
// variable gives the flag's value when the command line does not, so the
// command line wins over the environment, and the environment over the
// caller's default. Values are checked by the caller with flag_values.h's
// helpers, through Read(), which names a bad value's origin:
//   "--workers: expected a whole number in [1, 1024] (got 'x')"
//   "CLAWPLAN_WORKERS (--workers): expected a whole number in [1, 1024] (got 'x')"
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "clawplan/status.h"
#include "flags/environment.h"

namespace clawplan::flags {

// Where the value of a flag came from.
enum class ValueSource {
  kUnset,        // neither on the command line nor in its variable
  kCommandLine,  // --flag VALUE or --flag=VALUE (or a switch given)
  kEnvironment,  // the flag's variable (BindEnv)
};

class FlagParser {
 public:
  // A flag that takes a value; `repeatable` flags keep every occurrence.
  void AddValue(const std::string& name, const std::string& value_name, const std::string& help,
                bool repeatable = false);
  // A flag without a value (present or not).
  void AddSwitch(const std::string& name, const std::string& help);

  // Binds the value flag `name` (declared with AddValue before) to the
  // environment variable `variable` ("CLAWPLAN_LISTEN"): Parse takes the
  // variable's value, when it is set, for a flag the arguments do not give.
  // Help() shows the variable. Binding a switch or an undeclared flag is a
  // programming error and has no effect.
  void BindEnv(const std::string& name, const std::string& variable);

  // The default Help() shows for `name` ("127.0.0.1:50051", "4 (the
  // cores)"); help text only, Get() never returns it.
  void DescribeDefault(const std::string& name, const std::string& text);

  // Parses argv-style arguments (without the program and command names),
  // then reads the variables of the bound flags the arguments did not give
  // through `env`. INVALID_ARGUMENT naming the flag for an unknown flag, a
  // missing value, a value given to a switch, or a non-repeatable flag
  // given twice. Values themselves, including those of variables, are not
  // checked here (see Read).
  Status Parse(const std::vector<std::string>& args, const EnvLookup& env);
  // Parse(args, ProcessEnvironment()): reads only the variables bound with
  // BindEnv, so a parser without bindings never looks at the environment.
  Status Parse(const std::vector<std::string>& args);

  const std::vector<std::string>& positional() const { return positional_; }
  // The flag has a value: given on the command line, or from its variable.
  bool Has(const std::string& name) const { return values_.count(name) > 0; }
  // The (last) value of a value flag, if given (command line or variable).
  std::optional<std::string> Get(const std::string& name) const;
  // Every value of a repeatable flag, in order (a variable gives one).
  std::vector<std::string> GetAll(const std::string& name) const;

  // Where the value of `name` came from.
  ValueSource Source(const std::string& name) const;
  // The origin of `name`'s value as messages name it: "--name" for the
  // command line (and for an unset flag), "VAR (--name)" for a variable.
  std::string Origin(const std::string& name) const;
  // `status` (an error about `name`'s value, worded "--name: reason" as
  // flag_values.h's helpers word them) with the value's origin in front:
  // unchanged for a command-line value, "VAR (--name): reason" for a value
  // from VAR. A message not starting with "--name" gets "VAR (--name): "
  // put before it. OK stays OK.
  Status NameOrigin(const std::string& name, const Status& status) const;

  // If `name` has a value, parses it with `parse(name, text)` (one of
  // flag_values.h's helpers bound to its limits, or any function returning
  // a Result with their "--name: reason" errors) and stores the value in
  // *out; else leaves *out unchanged (the caller's default). A parse error
  // is returned through NameOrigin, and *out is then unchanged.
  template <typename T, typename ParseFn>
  Status Read(const std::string& name, ParseFn&& parse, T* out) const {
    const std::optional<std::string> text = Get(name);
    if (!text) return Status::Ok();
    auto value = std::forward<ParseFn>(parse)(name, *text);
    if (!value.ok()) return NameOrigin(name, value.status());
    *out = std::move(value).value();
    return Status::Ok();
  }

  // One line per flag: "  --name VALUE   help"; a flag with a variable or
  // a described default gets a second line under its help:
  // "env VAR, default TEXT".
  std::string Help() const;

 private:
  struct Spec {
    std::string value_name;  // empty for a switch
    std::string help;
    bool repeatable = false;
    std::string env;           // bound variable, empty if none
    std::string default_text;  // for Help(), empty if none
  };
  Status ParseArgs(const std::vector<std::string>& args);
  void ReadEnvironment(const EnvLookup& env);

  std::vector<std::string> order_;
  std::map<std::string, Spec> specs_;
  std::map<std::string, std::vector<std::string>> values_;
  std::set<std::string> from_env_;
  std::vector<std::string> positional_;
};

}  // namespace clawplan::flags
