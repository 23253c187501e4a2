// sim_claw: the simulated pneumatic claw (SimulatedPlant, real time) served
// as the claw's Modbus TCP valve controller (robot/driver/REGISTER_MAP.md),
// so that claw_adapter can be tried without hardware. A simulator, named as
// such: its dynamics are first order (robot/sim/simulated_plant.h).
//
//   sim_claw [--host 127.0.0.1] [--port 1502] [--unit-id 1] [--time-scale 1]
//
// Prints "listening on HOST:PORT" once serving; stops on SIGINT or SIGTERM.
#include <signal.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "flags/exit_codes.h"
#include "flags/flag_parser.h"
#include "flags/flag_values.h"
#include "robot/sim/plant_modbus_server.h"
#include "robot/sim/simulated_plant.h"

namespace {

constexpr const char* kUsage =
    "usage: sim_claw [--host ADDR] [--port N] [--unit-id ID] [--time-scale X]\n"
    "A simulated claw (four pneumatic cylinders) as a Modbus TCP server.\n";

int UsageError(const std::string& message) {
  std::fprintf(stderr, "sim_claw: %s\n%s", message.c_str(), kUsage);
  return clawplan::flags::kExitUsage;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace clawplan;
  flags::FlagParser flags;
  flags.AddValue("host", "ADDR", "address to listen on (default 127.0.0.1)");
  flags.AddValue("port", "N", "TCP port, 0 for any free one (default 1502)");
  flags.AddValue("unit-id", "ID", "Modbus unit id, 1..247 (default 1)");
  flags.AddValue("time-scale", "X", "plant seconds per wall second, (0, 100] (default 1)");
  flags.AddSwitch("help", "this text");
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (Status s = flags.Parse(args); !s.ok()) return UsageError(s.message());
  if (flags.Has("help")) {
    std::printf("%s%s", kUsage, flags.Help().c_str());
    return flags::kExitOk;
  }
  if (!flags.positional().empty()) {
    return UsageError("unexpected argument '" + flags.positional().front() + "'");
  }
  claw::PlantModbusServerOptions options;
  options.host = flags.Get("host").value_or("127.0.0.1");
  options.port = 1502;
  if (auto text = flags.Get("port")) {
    Result<std::size_t> port = flags::ParseCountFlag("port", *text, 0, 65535);
    if (!port.ok()) return UsageError(port.status().message());
    options.port = static_cast<int>(*port);
  }
  if (auto text = flags.Get("unit-id")) {
    Result<std::size_t> unit = flags::ParseCountFlag("unit-id", *text, 1, 247);
    if (!unit.ok()) return UsageError(unit.status().message());
    options.unit_id = static_cast<int>(*unit);
  }
  double time_scale = 1.0;
  if (auto text = flags.Get("time-scale")) {
    Result<double> scale = flags::ParseNumberFlag("time-scale", *text);
    if (!scale.ok()) return UsageError(scale.status().message());
    if (!(*scale > 0.0 && *scale <= 100.0)) {
      return UsageError("--time-scale: expected a number in (0, 100] (got '" + *text + "')");
    }
    time_scale = *scale;
  }

  // SIGINT/SIGTERM are taken by sigwait below, on this thread, so they are
  // blocked before any other thread starts.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

  claw::SimulatedPlant plant;
  if (Status s = plant.StartRealTime(std::chrono::milliseconds(5), time_scale); !s.ok()) {
    std::fprintf(stderr, "sim_claw: %s\n", s.message().c_str());
    return flags::kExitUnavailable;
  }
  Result<std::unique_ptr<claw::PlantModbusServer>> server =
      claw::PlantModbusServer::Start(&plant, options);
  if (!server.ok()) {
    std::fprintf(stderr, "sim_claw: %s\n", server.status().message().c_str());
    return flags::kExitUnavailable;
  }
  std::printf("listening on %s:%d\n", options.host.c_str(), (*server)->port());
  std::fflush(stdout);
  int signal_number = 0;
  sigwait(&stop_signals, &signal_number);
  (*server)->Stop();
  plant.StopRealTime();
  std::fprintf(stderr, "sim_claw: stopped (signal %d) after %ld requests\n", signal_number,
               (*server)->requests_served());
  return flags::kExitOk;
}
