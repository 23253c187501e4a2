#include "flags/environment.h"

#include <cstdlib>
#include <memory>
#include <utility>

namespace clawplan::flags {

EnvLookup ProcessEnvironment() {
  return [](const char* name) -> const char* { return std::getenv(name); };
}

EnvLookup FixedEnvironment(std::map<std::string, std::string> vars) {
  // Shared, so that copies of the lookup hand out pointers into one map.
  auto shared = std::make_shared<const std::map<std::string, std::string>>(std::move(vars));
  return [shared](const char* name) -> const char* {
    const auto it = shared->find(name);
    return it == shared->end() ? nullptr : it->second.c_str();
  };
}

}  // namespace clawplan::flags
