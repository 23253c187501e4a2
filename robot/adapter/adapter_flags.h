// The command line of claw_adapter (PROTOCOL.md), parsed into
// ClawAdapter::Options with flags::FlagParser.
//
//   claw_adapter --server HOST:PORT --modbus HOST:PORT --scans FILE|DIR|-
//                [--rate HZ] [--claw FILE.json] [--units m|mm|um]
//                [--tick-ms MS] [--top K] [--position-step M]
//                [--min-separation M] [--modbus-unit ID] [--modbus-timeout-ms MS]
//
// Every value is range-checked as text before it is converted (no NaN or
// 1e10 ever reaches an integer). Errors are INVALID_ARGUMENT with a message
// that starts with the flag ("--tick-ms: ..."); main() exits with
// flags::kExitUsage (2) for them.
#pragma once

#include <string>
#include <vector>

#include "clawplan/status.h"
#include "robot/adapter/claw_adapter.h"

namespace clawplan::adapter {

// The options of `args` (argv without the program name). INVALID_ARGUMENT
// for an unknown flag, a missing value, a positional argument, a missing
// --server, --modbus or --scans, or a value outside its range:
//   --modbus HOST:PORT  PORT a whole number in 1..65535
//   --modbus-unit       whole, 1..247       --modbus-timeout-ms  whole, 1..60000
//   --rate              (0, 1000] Hz        --tick-ms            whole, 1..1000
//   --top               whole, 1..100       --units              m, mm or um
//   --position-step     a length > 0 (m, or with a unit: 4um)
//   --min-separation    a length >= 0
// Files are not looked at (ClawAdapter::Create does).
Result<ClawAdapter::Options> ParseAdapterFlags(const std::vector<std::string>& args);

// True when `args` asks for the usage text (--help or -h anywhere).
bool AdapterHelpRequested(const std::vector<std::string>& args);

// The usage text: the synopsis, one line per flag, the exit codes.
std::string AdapterUsage();

}  // namespace clawplan::adapter
