// claw_adapter end to end on loopback: a real grasp_server, a
// PlantModbusServer over a real-time SimulatedPlant in this process, and
// claw_adapter as a subprocess with its stdin/stdout on pipes.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "clawplan/claw/claw_model_json.h"
#include "clawplan/io/scan_reader.h"
#include "clawplan/synth/synthetic_wall.h"
#include "core/claw/claw_test_walls.h"
#include "pipe_process.h"
#include "robot/controller/claw_controller_options.h"
#include "robot/sim/plant_modbus_server.h"
#include "robot/sim/simulated_plant.h"
#include "support/server_process.h"
#include "support/temp_dir.h"

namespace clawplan::testing {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;
using test_support::ReadFile;
using test_support::ServerProcess;
using test_support::TempDir;

std::string WriteWall(const TempDir& dir, const std::string& name, std::uint64_t seed) {
  RoughWallOptions o;
  o.nx = 60;
  o.ny = 60;
  o.seed = seed;
  const std::string path = dir.File(name);
  EXPECT_TRUE(WriteXyz(path, MakeGaussianRoughWall(o)).ok());
  return path;
}

int UnusedPort() {
  const int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr);
  socklen_t len = sizeof addr;
  getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  const int port = ntohs(addr.sin_port);
  close(fd);
  return port;
}

// The adapter's events, read as they come.
class Adapter {
 public:
  Adapter(const std::vector<std::string>& args, const std::string& stderr_path)
      : process_(Argv(args), stderr_path) {}
  static std::vector<std::string> Argv(const std::vector<std::string>& args) {
    std::vector<std::string> argv{CLAW_ADAPTER};
    argv.insert(argv.end(), args.begin(), args.end());
    return argv;
  }
  PipeProcess& process() { return process_; }

  // Reads events until `pred` holds for one (returned) or the timeout.
  std::optional<json> WaitFor(const std::function<bool(const json&)>& pred,
                              std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (true) {
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
          deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return std::nullopt;
      std::optional<std::string> line = process_.ReadLine(left);
      if (!line) return std::nullopt;
      json j = json::parse(*line, nullptr, false);
      EXPECT_FALSE(j.is_discarded()) << "not JSON: " << *line;
      if (j.is_discarded()) continue;
      events_.push_back(j);
      if (pred(j)) return j;
    }
  }
  std::optional<json> WaitState(const std::string& state, std::chrono::milliseconds timeout) {
    return WaitFor([&](const json& j) { return j["event"] == "state" && j["state"] == state; },
                   timeout);
  }
  const std::vector<json>& events() const { return events_; }
  std::string Dump() const {
    std::string s;
    for (const json& j : events_) s += j.dump() + "\n";
    return s;
  }

 private:
  PipeProcess process_;
  std::vector<json> events_;
};

struct Plant {
  claw::SimulatedPlant plant;
  std::unique_ptr<claw::PlantModbusServer> server;
  Plant() {
    EXPECT_TRUE(plant.StartRealTime(std::chrono::milliseconds(5), 1.0).ok());
    auto s = claw::PlantModbusServer::Start(&plant);
    EXPECT_TRUE(s.ok()) << s.status().ToString();
    if (s.ok()) server = std::move(s).value();
  }
  std::string address() const { return "127.0.0.1:" + std::to_string(server->port()); }
  double MinPressure() const {
    double m = 1e9;
    for (claw::Cylinder c : claw::kAllCylinders) m = std::min(m, plant.Read(c).pressure_kpa);
    return m;
  }
};

TEST(ClawAdapterTest, ScanPlanGraspHoldReleaseEndToEnd) {
  TempDir dir;
  ServerProcess server(GRASP_SERVER, {});
  ASSERT_TRUE(server.ok()) << server.error();
  Plant plant;
  ASSERT_TRUE(plant.server);
  const std::string scan = WriteWall(dir, "wall.xyz", 7);

  Adapter adapter({"--server", server.address(), "--modbus", plant.address(), "--scans", scan},
                  dir.File("adapter.err"));
  ASSERT_TRUE(adapter.process().ok());

  std::optional<json> plan =
      adapter.WaitFor([](const json& j) { return j["event"] == "plan"; }, 60s);
  ASSERT_TRUE(plan) << adapter.Dump() << ReadFile(dir.File("adapter.err"));
  EXPECT_EQ((*plan)["sequence_id"], 1);
  EXPECT_FALSE(plan->contains("error")) << plan->dump();
  ASSERT_TRUE((*plan)["poses"].is_array());
  // Either a best pose or the reason there is none.
  EXPECT_TRUE((*plan)["poses"].size() == 1 || !(*plan)["no_pose_reason"].get<std::string>().empty())
      << plan->dump();

  ASSERT_TRUE(adapter.process().WriteLine(R"({"command":"grasp"})"));
  ASSERT_TRUE(adapter.WaitState("pressurising", 5s)) << adapter.Dump();
  ASSERT_TRUE(adapter.WaitState("holding", 10s)) << adapter.Dump();
  // Holding is entered at >= set-point - tolerance (390 kPa) as read through
  // registers that round to whole counts, and the plant leaks a little after
  // that: what holding promises is the band above set-point - hysteresis,
  // which the controller refills from (ASan once saw 389.994 here).
  const claw_control::ClawControllerOptions controller;
  for (claw::Cylinder c : claw::kAllCylinders) {
    EXPECT_GE(plant.plant.Read(c).pressure_kpa,
              controller.setpoint_kpa - controller.hysteresis_kpa)
        << claw::CylinderName(c);
    EXPECT_GE(plant.plant.Read(c).pressure_kpa, controller.min_hold_kpa) << claw::CylinderName(c);
  }

  // Refused while the motion side does not vouch for the other claws.
  ASSERT_TRUE(adapter.process().WriteLine(R"({"command":"release","other_claws_holding":false})"));
  std::optional<json> refused =
      adapter.WaitFor([](const json& j) { return j["event"] == "command_result"; }, 5s);
  ASSERT_TRUE(refused) << adapter.Dump();
  EXPECT_EQ((*refused)["ok"], false);
  EXPECT_EQ((*refused)["state"], "holding");

  ASSERT_TRUE(adapter.process().WriteLine(R"({"command":"release","other_claws_holding":true})"));
  ASSERT_TRUE(adapter.WaitState("releasing", 5s)) << adapter.Dump();
  ASSERT_TRUE(adapter.WaitState("idle", 10s)) << adapter.Dump();
  EXPECT_LE(plant.MinPressure(), 20.0);

  // A bad command is an error event, not a crash.
  ASSERT_TRUE(adapter.process().WriteLine(R"({"command":"jump"})"));
  ASSERT_TRUE(adapter.WaitFor([](const json& j) { return j["event"] == "error"; }, 5s));

  adapter.process().CloseStdin();
  ASSERT_TRUE(adapter.WaitFor([](const json& j) { return j["event"] == "exit"; }, 5s));
  EXPECT_EQ(adapter.process().Wait(5s), 0);
}

// A wall and claw the planner finds a feasible pose on (the walls of
// tests/claw): the plan event carries it.
TEST(ClawAdapterTest, PlanEventCarriesTheBestFeasiblePose) {
  TempDir dir;
  ServerProcess server(GRASP_SERVER, {});
  ASSERT_TRUE(server.ok()) << server.error();
  Plant plant;
  ASSERT_TRUE(plant.server);
  const std::string scan = dir.File("two_band.xyz");
  ASSERT_TRUE(WriteXyz(scan, claw_test_walls::TwoBandWall(72, 58e-6, -58e-6)).ok());
  const std::string claw = dir.Write("claw.json", ClawModelToJson(claw_test_walls::SmallClaw()));
  Adapter adapter(
      {"--server", server.address(), "--modbus", plant.address(), "--scans", scan, "--claw", claw,
       "--position-step", "4e-6", "--min-separation", "20e-6", "--top", "3"},
      dir.File("adapter.err"));
  std::optional<json> plan =
      adapter.WaitFor([](const json& j) { return j["event"] == "plan"; }, 60s);
  ASSERT_TRUE(plan) << adapter.Dump() << ReadFile(dir.File("adapter.err"));
  ASSERT_EQ((*plan)["poses"].size(), 1u) << plan->dump();
  EXPECT_EQ((*plan)["poses"][0]["feasible"], true) << plan->dump();
  EXPECT_GT((*plan)["poses"][0]["holding_force_n"].get<double>(), 0.0) << plan->dump();
  EXPECT_EQ((*plan)["no_pose_reason"], "");
}

// grasp_server on a fixed port, so it can come back on the same address.
std::unique_ptr<PipeProcess> StartServerOn(int port, const std::string& err) {
  auto p = std::make_unique<PipeProcess>(
      std::vector<std::string>{GRASP_SERVER, "--listen", "127.0.0.1:" + std::to_string(port)}, err);
  std::optional<std::string> line = p->ReadLine(20s);
  EXPECT_TRUE(line && line->find("listening on") != std::string::npos)
      << (line ? *line : "no line") << ReadFile(err);
  return p;
}

TEST(ClawAdapterTest, PlannerRestartMidStreamAnswersEachPatchOnceAndClawKeepsHolding) {
  TempDir dir;
  const int port = UnusedPort();
  auto server = StartServerOn(port, dir.File("server1.err"));
  Plant plant;
  ASSERT_TRUE(plant.server);
  const std::string scans = dir.File("scans");
  ASSERT_EQ(system(("mkdir -p '" + scans + "'").c_str()), 0);
  constexpr int kScans = 8;
  for (int i = 0; i < kScans; ++i) {
    WriteWall(dir, "scans/wall" + std::to_string(i) + ".xyz", 100 + i);
  }
  Adapter adapter({"--server", "127.0.0.1:" + std::to_string(port), "--modbus", plant.address(),
                   "--scans", scans, "--rate", "4"},
                  dir.File("adapter.err"));
  ASSERT_TRUE(adapter.process().WriteLine(R"({"command":"grasp"})"));
  ASSERT_TRUE(adapter.WaitState("holding", 10s)) << adapter.Dump();
  ASSERT_TRUE(adapter.WaitFor([](const json& j) { return j["event"] == "plan"; }, 60s))
      << adapter.Dump();

  // Kill the planner mid-stream and bring it back on the same port.
  ASSERT_NE(server->SignalAndWait(SIGKILL, 5s), -1);
  server.reset();
  ASSERT_TRUE(adapter.WaitFor(
      [](const json& j) {
        return j["event"] == "link" && j["link"] == "planner" && j["up"] == false;
      },
      20s))
      << adapter.Dump();
  std::this_thread::sleep_for(1s);
  server = StartServerOn(port, dir.File("server2.err"));

  auto all_answered = [&]() {
    std::map<int, int> n;
    for (const json& j : adapter.events()) {
      if (j["event"] == "plan") ++n[j["sequence_id"].get<int>()];
    }
    return static_cast<int>(n.size()) == kScans;
  };
  ASSERT_TRUE(adapter.WaitFor([&](const json&) { return all_answered(); }, 90s)) << adapter.Dump();
  // A little longer: a late duplicate would show up now.
  adapter.WaitFor([](const json&) { return false; }, 1500ms);

  std::vector<int> ids;
  bool reconnected = false;
  for (const json& j : adapter.events()) {
    if (j["event"] == "plan") {
      ids.push_back(j["sequence_id"].get<int>());
      EXPECT_FALSE(j.contains("error")) << j.dump();
    }
    if (j["event"] == "link" && j["link"] == "planner" && j["up"] == true) reconnected = true;
    if (j["event"] == "state") {
      // Nothing leaves holding: the planner has no say over the claw.
      EXPECT_EQ(j["state"], j["state"] == "pressurising" ? "pressurising" : "holding") << j.dump();
    }
  }
  std::vector<int> expected;
  for (int i = 1; i <= kScans; ++i) expected.push_back(i);
  EXPECT_EQ(ids, expected) << adapter.Dump();  // each once, in order
  EXPECT_TRUE(reconnected) << adapter.Dump();
  if (getenv("CLAWPLAN_DUMP")) fprintf(stderr, "%s", adapter.Dump().c_str());
  EXPECT_GE(plant.MinPressure(), 370.0);
}

// A planner that freezes (SIGSTOP: its kernel still acknowledges TCP, so
// only the keepalive ping can tell) is reported down within the planner
// link's keepalive time (kPlannerKeepaliveTime + kPlannerKeepaliveTimeout,
// about 4 s), while the stream sits idle waiting for the next scan.
TEST(ClawAdapterTest, FrozenPlannerIsReportedDownWithinTheKeepaliveTime) {
  TempDir dir;
  const int port = UnusedPort();
  auto server = StartServerOn(port, dir.File("server.err"));
  Plant plant;
  ASSERT_TRUE(plant.server);
  const std::string wall = WriteWall(dir, "wall.xyz", 5);
  Adapter adapter({"--server", "127.0.0.1:" + std::to_string(port), "--modbus", plant.address(),
                   "--scans", "-"},
                  dir.File("adapter.err"));
  ASSERT_TRUE(adapter.process().WriteLine(wall));
  ASSERT_TRUE(adapter.WaitFor([](const json& j) { return j["event"] == "plan"; }, 60s))
      << adapter.Dump();
  std::this_thread::sleep_for(500ms);  // the stream is idle now

  ASSERT_EQ(kill(server->pid(), SIGSTOP), 0);
  const auto stopped = std::chrono::steady_clock::now();
  const std::optional<json> down = adapter.WaitFor(
      [](const json& j) {
        return j["event"] == "link" && j["link"] == "planner" && j["up"] == false;
      },
      30s);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - stopped).count();
  kill(server->pid(), SIGCONT);
  ASSERT_TRUE(down) << "a frozen planner was never reported down\n" << adapter.Dump();
  std::fprintf(stderr, "planner link down %.2f s after SIGSTOP\n", seconds);
  // The documented ~4 s plus a generous allowance for a loaded machine
  // (sanitizer builds); without keepalive the link would never go down.
  EXPECT_LT(seconds, 4.0 + 8.0) << adapter.Dump();
  EXPECT_NE(down->value("error", std::string()), "") << down->dump();
}

TEST(ClawAdapterTest, ModbusServerStoppedIsALinkFaultAndNeverVents) {
  TempDir dir;
  ServerProcess server(GRASP_SERVER, {});
  ASSERT_TRUE(server.ok()) << server.error();
  Plant plant;
  ASSERT_TRUE(plant.server);
  const std::string scan = WriteWall(dir, "wall.xyz", 3);
  Adapter adapter({"--server", server.address(), "--modbus", plant.address(), "--scans", scan},
                  dir.File("adapter.err"));
  ASSERT_TRUE(adapter.process().WriteLine(R"({"command":"grasp"})"));
  ASSERT_TRUE(adapter.WaitState("holding", 10s)) << adapter.Dump();
  const std::size_t before = adapter.events().size();

  plant.server->Stop();
  ASSERT_TRUE(adapter.WaitFor(
      [](const json& j) {
        return j["event"] == "link" && j["link"] == "modbus" && j["up"] == false;
      },
      10s))
      << adapter.Dump();
  ASSERT_TRUE(adapter.WaitFor(
      [](const json& j) { return j["event"] == "fault" && j["fault"] == "link_lost"; }, 10s))
      << adapter.Dump();
  // What must not happen: any vent opened or the claw letting go.
  adapter.WaitFor([](const json&) { return false; }, 2s);
  for (std::size_t i = before; i < adapter.events().size(); ++i) {
    const json& j = adapter.events()[i];
    if (j["event"] == "valve") {
      EXPECT_EQ(j["message"].get<std::string>().find("vent on"), std::string::npos) << j.dump();
    }
    if (j["event"] == "state") {
      EXPECT_EQ(j["state"], "holding_degraded") << j.dump();
    }
  }
  EXPECT_GE(plant.MinPressure(), 370.0);
  for (claw::Cylinder c : claw::kAllCylinders) {
    EXPECT_GE(plant.plant.Read(c).pressure_kpa, 370.0) << claw::CylinderName(c);
  }

  // The valve controller comes back on the same port: link up, and the
  // controller returns to holding by itself once all reads are valid.
  claw::PlantModbusServerOptions again;
  again.port = plant.server->port();
  plant.server.reset();
  auto back = claw::PlantModbusServer::Start(&plant.plant, again);
  ASSERT_TRUE(back.ok()) << back.status().ToString();
  plant.server = std::move(back).value();
  ASSERT_TRUE(adapter.WaitFor(
      [](const json& j) {
        return j["event"] == "link" && j["link"] == "modbus" && j["up"] == true;
      },
      10s))
      << adapter.Dump();
  ASSERT_TRUE(adapter.WaitState("holding", 10s)) << adapter.Dump();
  EXPECT_GE(plant.MinPressure(), 370.0);
}

}  // namespace
}  // namespace clawplan::testing
