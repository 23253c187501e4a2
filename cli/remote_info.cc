#include "cli/remote_info.h"

#include <cstdio>

#include <nlohmann/json.hpp>

#include "clawplan/client/planner_client.h"
#include "cli/remote_common.h"
#include "flags/exit_codes.h"

namespace clawplan::cli {
namespace {

constexpr double kDefaultDeadlineS = 10;
constexpr int kDefaultAttempts = 4;

void DeclareFlags(flags::FlagParser& f, bool info) {
  AddConnectionFlags(f, kDefaultDeadlineS, kDefaultAttempts);
  if (info) f.AddSwitch("json", "print the answer as JSON");
  f.AddSwitch("help", "show this help");
}

std::string Help(const char* command, bool info) {
  flags::FlagParser f;
  DeclareFlags(f, info);
  return std::string("usage: grasp_client ") + command + " --server HOST:PORT [flags]\n" +
         (info ? "Prints the server's version, limits and default parameters.\n"
               : "Asks the server's health service; exit 0 when SERVING, 6 otherwise.\n") +
         "\nflags:\n" + f.Help();
}

// Parses the flags and connects; on failure prints the error and sets
// `exit_code`.
std::unique_ptr<client::PlannerClient> Open(const char* command, bool info,
                                            const std::vector<std::string>& args,
                                            flags::FlagParser& flags,
                                            client::ClientOptions& options, int& exit_code) {
  DeclareFlags(flags, info);
  exit_code = flags::kExitOk;
  if (Status s = flags.Parse(args); !s.ok()) {
    exit_code = PrintError(command, s.message(), flags::ExitCodeFor(s));
    return nullptr;
  }
  if (flags.Has("help")) {
    std::fputs(Help(command, info).c_str(), stdout);
    return nullptr;
  }
  if (!flags.positional().empty()) {
    exit_code = PrintError(command, "unexpected argument '" + flags.positional()[0] + "'",
                           flags::kExitUsage);
    return nullptr;
  }
  Result<client::ClientOptions> o =
      ParseConnectionFlags(flags, kDefaultDeadlineS, kDefaultAttempts);
  if (!o.ok()) {
    exit_code = PrintError(command, o.status().message(), flags::ExitCodeFor(o.status()));
    return nullptr;
  }
  options = *o;
  Result<std::unique_ptr<client::PlannerClient>> c = client::PlannerClient::Connect(options);
  if (!c.ok()) {
    exit_code = PrintError(command, c.status().message(), flags::ExitCodeFor(c.status()));
    return nullptr;
  }
  return std::move(c).value();
}

std::string Vec(const grasp::v1::Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%g, %g, %g)", v.x(), v.y(), v.z());
  return buf;
}

}  // namespace

int RunInfoCommand(const std::vector<std::string>& args) {
  flags::FlagParser flags;
  client::ClientOptions options;
  int exit_code = flags::kExitOk;
  std::unique_ptr<client::PlannerClient> c = Open("info", true, args, flags, options, exit_code);
  if (!c) return exit_code;
  Result<grasp::v1::ServerInfo> info = c->GetServerInfo();
  if (!info.ok()) {
    return PrintError("info", ServerError(options, info.status()),
                      flags::ExitCodeFor(info.status()));
  }
  const grasp::v1::DiscriminatorParams& d = info->defaults();
  if (flags.Has("json")) {
    nlohmann::json directions = nlohmann::json::array();
    for (const grasp::v1::Vec3& v : d.drag_directions()) {
      directions.push_back(nlohmann::json::array({v.x(), v.y(), v.z()}));
    }
    const nlohmann::json doc = {{"server", options.address},
                                {"version", info->version()},
                                {"max_points", info->max_points()},
                                {"max_message_bytes", info->max_message_bytes()},
                                {"worker_threads", info->worker_threads()},
                                {"queue_capacity", info->queue_capacity()},
                                {"auth_required", info->auth_required()},
                                {"tls", info->tls()},
                                {"defaults",
                                 {{"hook_radius_m", d.hook_radius_m()},
                                  {"theta_min_deg", d.theta_min_deg()},
                                  {"drag_directions", directions},
                                  {"include_boundary", d.include_boundary()},
                                  {"tolerance", d.tolerance()}}}};
    std::printf("%s\n", doc.dump(1).c_str());
    return flags::kExitOk;
  }
  std::printf("grasp_server %s at %s\n", info->version().c_str(), options.address.c_str());
  std::printf("  workers %u, queue %u\n", info->worker_threads(), info->queue_capacity());
  std::printf("  max points %llu per request, max message %llu bytes\n",
              static_cast<unsigned long long>(info->max_points()),
              static_cast<unsigned long long>(info->max_message_bytes()));
  std::printf("  auth required: %s, tls: %s\n", info->auth_required() ? "yes" : "no",
              info->tls() ? "yes" : "no");
  std::string directions;
  for (const grasp::v1::Vec3& v : d.drag_directions()) {
    directions += (directions.empty() ? "" : " ") + Vec(v);
  }
  std::printf(
      "  defaults: hook radius %g um, theta_min %g deg, drag %s, include boundary %s, "
      "tolerance %g\n",
      d.hook_radius_m() * 1e6, d.theta_min_deg(), directions.c_str(),
      d.include_boundary() ? "yes" : "no", d.tolerance());
  return flags::kExitOk;
}

int RunHealthCommand(const std::vector<std::string>& args) {
  flags::FlagParser flags;
  client::ClientOptions options;
  int exit_code = flags::kExitOk;
  std::unique_ptr<client::PlannerClient> c = Open("health", false, args, flags, options, exit_code);
  if (!c) return exit_code;
  Result<bool> serving = c->CheckHealth();
  if (!serving.ok()) {
    return PrintError("health", ServerError(options, serving.status()), flags::kExitUnavailable);
  }
  if (!*serving) {
    std::printf("NOT_SERVING\n");
    return flags::kExitUnavailable;
  }
  std::printf("SERVING\n");
  return flags::kExitOk;
}

}  // namespace clawplan::cli
