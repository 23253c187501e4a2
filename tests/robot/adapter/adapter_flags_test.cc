// claw_adapter's command line: ParseAdapterFlags in process, and the
// claw_adapter binary refusing bad flags with exit code 2 and a message
// naming the flag (before it connects to anything).
#include "robot/adapter/adapter_flags.h"

#include <cstdlib>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "flags/exit_codes.h"
#include "support/command_run.h"
#include "support/temp_dir.h"

namespace clawplan::adapter {
namespace {

std::vector<std::string> Base() {
  return {"--server", "127.0.0.1:50051", "--modbus", "127.0.0.1:1502", "--scans", "wall.xyz"};
}

std::vector<std::string> With(std::vector<std::string> extra) {
  std::vector<std::string> args = Base();
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

// Every flag and value the binary test below refuses, with the text the
// message must contain.
struct BadFlag {
  std::vector<std::string> args;
  std::string names;
};

std::vector<BadFlag> BadFlags() {
  return {
      {With({"--modbus-unit", "nan"}), "--modbus-unit"},
      {With({"--modbus-unit", "1e10"}), "--modbus-unit"},
      {With({"--modbus-unit", "0"}), "--modbus-unit"},
      {With({"--modbus-unit", "1.5"}), "--modbus-unit"},
      {With({"--modbus-timeout-ms", "1e10"}), "--modbus-timeout-ms"},
      {With({"--modbus-timeout-ms", "inf"}), "--modbus-timeout-ms"},
      {With({"--tick-ms", "0"}), "--tick-ms"},
      {With({"--tick-ms", "-nan"}), "--tick-ms"},
      {With({"--top", "1.5"}), "--top"},
      {With({"--top", "1e10"}), "--top"},
      {With({"--rate", "-1"}), "--rate"},
      {With({"--rate", "nan"}), "--rate"},
      {With({"--position-step", "0"}), "--position-step"},
      {With({"--min-separation", "-1"}), "--min-separation"},
      {With({"--units", "inch"}), "--units"},
      {With({"--tls-cert", "client.pem"}), "--tls-cert"},
      {With({"--token-file", "/nonexistent/token"}), "--token-file"},
      {{"--server", "127.0.0.1:50051", "--modbus", "127.0.0.1:99999", "--scans", "w.xyz"},
       "--modbus"},
      {{"--server", "127.0.0.1:50051", "--modbus", "127.0.0.1", "--scans", "w.xyz"}, "--modbus"},
      {With({"--frobnicate", "1"}), "--frobnicate"},
      {With({"--top"}), "--top"},
      {{"--modbus", "127.0.0.1:1502", "--scans", "w.xyz"}, "--server"},
      {{"--server", "127.0.0.1:50051", "--scans", "w.xyz"}, "--modbus"},
      {{"--server", "127.0.0.1:50051", "--modbus", "127.0.0.1:1502"}, "--scans"},
  };
}

std::string Join(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) s += " '" + a + "'";
  return s;
}

// The connection as grasp_client takes it: token file and TLS files, and
// CLAWPLAN_SERVER / CLAWPLAN_TOKEN_FILE / ... when the flags are absent.
TEST(ParseAdapterFlagsTest, TokenFileTlsAndTheEnvironment) {
  const test_support::TempDir dir;
  const std::string token = dir.File("token");
  test_support::WriteFile(token, "s3cret\n");
  Result<ClawAdapter::Options> o =
      ParseAdapterFlags(With({"--token-file", token, "--tls-ca", "ca.pem", "--tls-cert", "c.pem",
                              "--tls-key", "k.pem", "--tls-server-name", "planner.lab"}));
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_EQ(o->token, "s3cret");
  EXPECT_FALSE(o->tls);
  EXPECT_EQ(o->tls_ca_file, "ca.pem");
  EXPECT_EQ(o->tls_client_cert_file, "c.pem");
  EXPECT_EQ(o->tls_client_key_file, "k.pem");
  EXPECT_EQ(o->tls_server_name, "planner.lab");

  setenv("CLAWPLAN_SERVER", "planner.lab:50051", 1);
  setenv("CLAWPLAN_TOKEN_FILE", token.c_str(), 1);
  o = ParseAdapterFlags({"--modbus", "127.0.0.1:1502", "--scans", "w.xyz"});
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_EQ(o->server, "planner.lab:50051");
  EXPECT_EQ(o->token, "s3cret");
  o = ParseAdapterFlags(Base());  // the command line wins
  ASSERT_TRUE(o.ok());
  EXPECT_EQ(o->server, "127.0.0.1:50051");
  setenv("CLAWPLAN_TOKEN_FILE", dir.File("missing").c_str(), 1);
  o = ParseAdapterFlags(Base());
  ASSERT_FALSE(o.ok());
  EXPECT_NE(o.status().message().find("CLAWPLAN_TOKEN_FILE (--token-file)"), std::string::npos)
      << o.status().message();
  unsetenv("CLAWPLAN_SERVER");
  unsetenv("CLAWPLAN_TOKEN_FILE");
}

TEST(ParseAdapterFlagsTest, DefaultsAndEveryFlag) {
  Result<ClawAdapter::Options> d = ParseAdapterFlags(Base());
  ASSERT_TRUE(d.ok()) << d.status().ToString();
  EXPECT_EQ(d->server, "127.0.0.1:50051");
  EXPECT_EQ(d->modbus_host, "127.0.0.1");
  EXPECT_EQ(d->modbus_port, 1502);
  EXPECT_EQ(d->scans, "wall.xyz");
  EXPECT_EQ(d->modbus_unit, 1);
  EXPECT_EQ(d->modbus_timeout.count(), 200);
  EXPECT_EQ(d->tick_period.count(), 20);
  EXPECT_EQ(d->top, 1);
  EXPECT_EQ(d->rate_hz, 1.0);
  EXPECT_EQ(d->units, LengthUnit::kMetre);
  EXPECT_EQ(d->position_step_m, 0.0);
  EXPECT_LT(d->min_separation_m, 0.0);
  EXPECT_EQ(d->claw_file, "");

  Result<ClawAdapter::Options> o = ParseAdapterFlags(
      With({"--modbus-unit", "247", "--modbus-timeout-ms", "1e3", "--tick-ms", "5", "--top", "3",
            "--rate", "0.5", "--units", "mm", "--position-step", "4e-6", "--min-separation", "20um",
            "--claw", "c.json"}));
  ASSERT_TRUE(o.ok()) << o.status().ToString();
  EXPECT_EQ(o->modbus_unit, 247);
  EXPECT_EQ(o->modbus_timeout.count(), 1000);
  EXPECT_EQ(o->tick_period.count(), 5);
  EXPECT_EQ(o->top, 3);
  EXPECT_EQ(o->rate_hz, 0.5);
  EXPECT_EQ(o->units, LengthUnit::kMillimetre);
  EXPECT_DOUBLE_EQ(o->position_step_m, 4e-6);
  EXPECT_DOUBLE_EQ(o->min_separation_m, 20e-6);
  EXPECT_EQ(o->claw_file, "c.json");
}

TEST(ParseAdapterFlagsTest, RefusesBadValuesNamingTheFlag) {
  for (const BadFlag& bad : BadFlags()) {
    Result<ClawAdapter::Options> o = ParseAdapterFlags(bad.args);
    ASSERT_FALSE(o.ok()) << Join(bad.args);
    EXPECT_EQ(o.status().code(), StatusCode::kInvalidArgument) << Join(bad.args);
    EXPECT_NE(o.status().message().find(bad.names), std::string::npos)
        << Join(bad.args) << ": " << o.status().message();
    EXPECT_EQ(flags::ExitCodeFor(o.status()), flags::kExitUsage);
  }
  EXPECT_FALSE(ParseAdapterFlags(With({"extra"})).ok());
}

TEST(ParseAdapterFlagsTest, Help) {
  EXPECT_TRUE(AdapterHelpRequested({"--server", "x", "--help"}));
  EXPECT_TRUE(AdapterHelpRequested({"-h"}));
  EXPECT_FALSE(AdapterHelpRequested(Base()));
  const std::string usage = AdapterUsage();
  for (const char* flag : {"--server", "--modbus", "--scans", "--tick-ms", "--modbus-unit"}) {
    EXPECT_NE(usage.find(flag), std::string::npos) << flag;
  }
}

TEST(ClawAdapterBinaryTest, BadFlagsExitTwoNamingTheFlag) {
  for (const BadFlag& bad : BadFlags()) {
    const test_support::CommandRun r =
        test_support::RunCommand(std::string("'") + CLAW_ADAPTER + "'" + Join(bad.args));
    EXPECT_EQ(r.exit_code, flags::kExitUsage) << Join(bad.args) << "\n" << r.err;
    EXPECT_NE(r.err.find("claw_adapter: "), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(bad.names), std::string::npos) << Join(bad.args) << "\n" << r.err;
    EXPECT_EQ(r.out, "") << Join(bad.args);
  }
}

TEST(ClawAdapterBinaryTest, MissingFilesExitThreeAndHelpZero) {
  test_support::TempDir dir;
  const std::string wall = dir.Write("wall.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  const std::string bin = std::string("'") + CLAW_ADAPTER + "'";
  const std::string base = " --server 127.0.0.1:1 --modbus 127.0.0.1:1 ";
  test_support::CommandRun r = test_support::RunCommand(bin + base + "--scans /nonexistent.xyz");
  EXPECT_EQ(r.exit_code, flags::kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("--scans"), std::string::npos) << r.err;
  r = test_support::RunCommand(bin + base + "--scans '" + wall + "' --claw /nonexistent.json");
  EXPECT_EQ(r.exit_code, flags::kExitBadInput) << r.err;
  EXPECT_NE(r.err.find("--claw"), std::string::npos) << r.err;
  const std::string bad_claw = dir.Write("claw.json", "{not json");
  r = test_support::RunCommand(bin + base + "--scans '" + wall + "' --claw '" + bad_claw + "'");
  EXPECT_EQ(r.exit_code, flags::kExitBadInput) << r.err;
  r = test_support::RunCommand(bin + " --help");
  EXPECT_EQ(r.exit_code, flags::kExitOk) << r.err;
  EXPECT_NE(r.out.find("--modbus-timeout-ms"), std::string::npos) << r.out;
}

}  // namespace
}  // namespace clawplan::adapter
