#include "flags/flag_parser.h"

#include <algorithm>

namespace clawplan::flags {

void FlagParser::AddValue(const std::string& name, const std::string& value_name,
                          const std::string& help, bool repeatable) {
  order_.push_back(name);
  specs_[name] = Spec{value_name, help, repeatable, "", ""};
}

void FlagParser::AddSwitch(const std::string& name, const std::string& help) {
  order_.push_back(name);
  specs_[name] = Spec{"", help, false, "", ""};
}

void FlagParser::BindEnv(const std::string& name, const std::string& variable) {
  const auto spec = specs_.find(name);
  if (spec == specs_.end() || spec->second.value_name.empty()) return;
  spec->second.env = variable;
}

void FlagParser::DescribeDefault(const std::string& name, const std::string& text) {
  const auto spec = specs_.find(name);
  if (spec != specs_.end()) spec->second.default_text = text;
}

Status FlagParser::Parse(const std::vector<std::string>& args, const EnvLookup& env) {
  CLAWPLAN_RETURN_IF_ERROR(ParseArgs(args));
  ReadEnvironment(env);
  return Status::Ok();
}

Status FlagParser::Parse(const std::vector<std::string>& args) {
  return Parse(args, ProcessEnvironment());
}

Status FlagParser::ParseArgs(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> value;
    if (const auto eq = name.find('='); eq != std::string::npos) {
      value = name.substr(eq + 1);
      name.resize(eq);
    }
    const auto spec = specs_.find(name);
    if (spec == specs_.end()) {
      return InvalidArgument("unknown flag --" + name + " (see --help)");
    }
    if (spec->second.value_name.empty()) {
      if (value) return InvalidArgument("flag --" + name + " takes no value");
      values_[name].push_back("");
      continue;
    }
    if (!value) {
      if (i + 1 >= args.size()) {
        return InvalidArgument("flag --" + name + " needs a value (" + spec->second.value_name +
                               ")");
      }
      value = args[++i];
    }
    auto& slot = values_[name];
    if (!slot.empty() && !spec->second.repeatable) {
      return InvalidArgument("flag --" + name + " given more than once");
    }
    slot.push_back(*value);
  }
  return Status::Ok();
}

void FlagParser::ReadEnvironment(const EnvLookup& env) {
  if (!env) return;
  for (const auto& [name, spec] : specs_) {
    if (spec.env.empty() || values_.count(name) > 0) continue;
    if (const char* value = env(spec.env.c_str())) {
      values_[name].push_back(value);
      from_env_.insert(name);
    }
  }
}

std::optional<std::string> FlagParser::Get(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end() || it->second.empty()) return std::nullopt;
  return it->second.back();
}

std::vector<std::string> FlagParser::GetAll(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::vector<std::string>{} : it->second;
}

ValueSource FlagParser::Source(const std::string& name) const {
  if (values_.count(name) == 0) return ValueSource::kUnset;
  return from_env_.count(name) > 0 ? ValueSource::kEnvironment : ValueSource::kCommandLine;
}

std::string FlagParser::Origin(const std::string& name) const {
  if (Source(name) != ValueSource::kEnvironment) return "--" + name;
  return specs_.at(name).env + " (--" + name + ")";
}

Status FlagParser::NameOrigin(const std::string& name, const Status& status) const {
  if (status.ok() || Source(name) != ValueSource::kEnvironment) return status;
  const std::string flag = "--" + name;
  const std::string& message = status.message();
  const bool names_flag =
      message.compare(0, flag.size(), flag) == 0 &&
      (message.size() == flag.size() || message[flag.size()] == ':' || message[flag.size()] == ' ');
  return Status(status.code(), names_flag ? Origin(name) + message.substr(flag.size())
                                          : Origin(name) + ": " + message);
}

std::string FlagParser::Help() const {
  std::size_t width = 0;
  std::vector<std::string> heads;
  for (const std::string& name : order_) {
    const Spec& s = specs_.at(name);
    heads.push_back("--" + name + (s.value_name.empty() ? "" : " " + s.value_name));
    width = std::max(width, heads.back().size());
  }
  const std::string indent(width + 4, ' ');  // "  " + head column + "  "
  std::string out;
  for (std::size_t i = 0; i < order_.size(); ++i) {
    const Spec& s = specs_.at(order_[i]);
    out += "  " + heads[i] + std::string(width + 2 - heads[i].size(), ' ') + s.help +
           (s.repeatable ? " (repeatable)" : "") + "\n";
    std::string second = s.env.empty() ? "" : "env " + s.env;
    if (!s.default_text.empty()) {
      second += std::string(second.empty() ? "" : ", ") + "default " + s.default_text;
    }
    if (!second.empty()) out += indent + second + "\n";
  }
  return out;
}

}  // namespace clawplan::flags
