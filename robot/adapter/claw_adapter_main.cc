// claw_adapter: the robot-side daemon (ClawAdapter, claw_adapter.h) with
// the claw's Modbus TCP valve controller, events on stdout and commands on
// stdin. See PROTOCOL.md and --help; exit codes from flags/exit_codes.h.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "flags/exit_codes.h"
#include "robot/adapter/adapter_flags.h"
#include "robot/adapter/claw_adapter.h"
#include "robot/driver/modbus_claw_driver.h"

int main(int argc, char** argv) {
  namespace flags = clawplan::flags;
  using clawplan::adapter::ClawAdapter;
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (clawplan::adapter::AdapterHelpRequested(args)) {
    std::fputs(clawplan::adapter::AdapterUsage().c_str(), stdout);
    return flags::kExitOk;
  }
  clawplan::Result<ClawAdapter::Options> options = clawplan::adapter::ParseAdapterFlags(args);
  if (!options.ok()) {
    std::fprintf(stderr, "claw_adapter: %s\n(claw_adapter --help for the flags)\n",
                 options.status().message().c_str());
    return flags::kExitUsage;
  }
  clawplan::claw::ModbusClawDriverOptions modbus;
  modbus.host = options->modbus_host;
  modbus.port = options->modbus_port;
  modbus.unit_id = options->modbus_unit;
  modbus.response_timeout = options->modbus_timeout;
  auto driver = clawplan::claw::ModbusClawDriver::Create(modbus);
  if (!driver.ok()) {
    std::fprintf(stderr, "claw_adapter: --modbus: %s\n", driver.status().message().c_str());
    return flags::ExitCodeFor(driver.status());
  }
  auto adapter =
      ClawAdapter::Create(*options, std::move(driver).value(), [](const nlohmann::json& event) {
        const std::string line =
            event.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) + "\n";
        std::fwrite(line.data(), 1, line.size(), stdout);
        std::fflush(stdout);
      });
  if (!adapter.ok()) {
    std::fprintf(stderr, "claw_adapter: %s\n", adapter.status().message().c_str());
    return flags::ExitCodeFor(adapter.status());
  }
  const clawplan::Status run = (*adapter)->Run(std::cin);
  if (!run.ok()) std::fprintf(stderr, "claw_adapter: %s\n", run.ToString().c_str());
  return flags::ExitCodeFor(run);
}
