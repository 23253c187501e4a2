// Environment variables as flag values: the lookup FlagParser reads them
// through, injectable so that tests never set the real environment.
#pragma once

#include <functional>
#include <map>
#include <string>

namespace clawplan::flags {

// Looks a variable up: its value, or nullptr when it is unset. A variable
// set to the empty string is set (its value is ""). The returned pointer
// stays valid at least until the lookup is called again or destroyed.
using EnvLookup = std::function<const char*(const char* name)>;

// The process environment (std::getenv). Not thread-safe against setenv.
EnvLookup ProcessEnvironment();

// A fixed environment holding exactly `vars` (a copy); every other name is
// unset. For tests, and for tools that read no environment.
EnvLookup FixedEnvironment(std::map<std::string, std::string> vars = {});

}  // namespace clawplan::flags
