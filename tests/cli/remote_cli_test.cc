// grasp_client's remote commands as a user runs them: the real binary
// against a real grasp_server, exit codes, one-line errors, and the JSON of
// `analyze --server` equal to that of `analyze --local`.
#include <signal.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "clawplan/units.h"
#include "cli/multiscale_plan_inputs.h"
#include "cli/remote_analyze.h"
#include "client/unused_loopback_address.h"
#include "core/claw/claw_test_walls.h"
#include "support/command_run.h"
#include "support/server_process.h"
#include "support/temp_dir.h"
#include "support/wall_requests.h"

namespace clawplan {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test_support::CommandRun;
using test_support::ReadFile;
using ::testing::HasSubstr;
using ::testing::MatchesRegex;

class RemoteCliTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    server_ = new test_support::ServerProcess(GRASP_SERVER, {"--workers", "2", "--queue", "8"});
  }
  static void TearDownTestSuite() {
    delete server_;
    server_ = nullptr;
  }

  void SetUp() override { ASSERT_TRUE(server_->ok()) << server_->error(); }

  const std::string& address() const { return server_->address(); }

  // grasp_client `args`.
  CommandRun Exec(const std::string& args) const {
    return test_support::RunCommand(std::string(GRASP_CLIENT) + " " + args);
  }

  // A rough wall written as XYZ text in micrometres (17 digits).
  fs::path WallFile(const fs::path& path, std::size_t n, std::uint64_t seed) {
    const PointPatch wall = test_support::RoughWall(n, n, seed);
    std::ofstream s(path);
    s.precision(17);
    s << "# synthetic wall, micrometres\n";
    for (const auto& p : wall.points)
      s << p.x() * 1e6 << " " << p.y() * 1e6 << " " << p.z() * 1e6 << "\n";
    return path;
  }

  // The multi-scale scene of tests/core/claw/multiscale_planner_test.cc as
  // files: a flat 1 mm claw-scale grid at 24 µm, a 97 x 97 texture patch at
  // 4 µm in its middle, and the 60 µm small claw.
  struct MultiScaleFiles {
    fs::path wall, fine, claw;
  };
  MultiScaleFiles WriteMultiScaleFiles() const {
    MultiScaleFiles f{dir_.File("coarse.xyz"), dir_.File("texture.xyz"), dir_.File("claw.json")};
    std::ofstream(f.wall) << test_support::XyzMicrometres(claw_test_walls::FlatClawScale(43, 24e-6));
    std::ofstream(f.fine) << test_support::XyzMicrometres(claw_test_walls::FineTexture(22));
    std::ofstream(f.claw) << test_support::kSmallClaw60Json;
    return f;
  }

  static test_support::ServerProcess* server_;
  const test_support::TempDir dir_;
};

test_support::ServerProcess* RemoteCliTest::server_ = nullptr;

// Removes what may legitimately differ between two runs: the timings.
void Normalise(json& local, json& remote) {
  local.erase("timing_s");
  remote.erase("timing_s");
}

class RemoteAnalyzeJsonTest : public RemoteCliTest,
                              public ::testing::WithParamInterface<const char*> {};

TEST_P(RemoteAnalyzeJsonTest, ServerJsonEqualsLocalJson) {
  const fs::path wall = WallFile(dir_.File("wall.xyz"), 36, 5);
  const std::string flags = std::string("--units um ") + GetParam();
  const CommandRun local = Exec("analyze " + wall.string() + " --local " + flags + " --json " +
                                dir_.File("local.json") + " --quiet");
  ASSERT_EQ(local.exit_code, 0) << local.err;
  const CommandRun remote = Exec("analyze " + wall.string() + " --server " + address() + " " +
                                 flags + " --json " + dir_.File("remote.json") + " --quiet");
  ASSERT_EQ(remote.exit_code, 0) << remote.err;
  EXPECT_EQ(remote.out, "");
  json l = json::parse(ReadFile(dir_.File("local.json")));
  json r = json::parse(ReadFile(dir_.File("remote.json")));
  ASSERT_TRUE(r.contains("timing_s"));
  ASSERT_TRUE(r["timing_s"].contains("total"));
  Normalise(l, r);
  // Same document, byte for byte once timings are out.
  EXPECT_EQ(l.dump(1), r.dump(1));
  EXPECT_GT(l["stats"]["candidate_triangles"].get<long>(), 0);
}

INSTANTIATE_TEST_SUITE_P(
    Flags, RemoteAnalyzeJsonTest,
    ::testing::Values(
        "--claw-directions --triangle-details",
        "--theta-min 35 --hook-radius 12um --direction 0.2,-1,0 --include-boundary",
        "--wall-frame --up 0,1,0 --resample 5um --crop -60um,60um,-60um,60um",
        "--no-roughness --theta-min 10.6" /* RadToDeg(DegToRad(10.6)) round trip is off by an ulp */));

// --fan-out over two servers (this suite's and one more): the same JSON as
// --local apart from timings and the work counters (sums over tiles).
class FanOutJsonTest : public RemoteCliTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(FanOutJsonTest, FanOutJsonEqualsLocalJson) {
  test_support::ServerProcess second(GRASP_SERVER, {"--workers", "1"});
  ASSERT_TRUE(second.ok()) << second.error();
  const fs::path wall = WallFile(dir_.File("wall.xyz"), 64, 9);
  const std::string flags = std::string("--units um ") + GetParam();
  const CommandRun local = Exec("analyze " + wall.string() + " --local " + flags + " --json " +
                                dir_.File("local.json") + " --quiet");
  ASSERT_EQ(local.exit_code, 0) << local.err;
  const CommandRun fan =
      Exec("analyze " + wall.string() + " --server ipv4:" + address() + "," + second.address() +
           " --fan-out --tile-points 1000 " + flags + " --json " + dir_.File("fan.json"));
  ASSERT_EQ(fan.exit_code, 0) << fan.err;
  EXPECT_THAT(fan.err, MatchesRegex("(.|\n)*fan-out: [0-9]+ tiles .* retries; ipv4:(.|\n)*"));
  json l = json::parse(ReadFile(dir_.File("local.json")));
  json r = json::parse(ReadFile(dir_.File("fan.json")));
  Normalise(l, r);
  l.erase("stats");
  r.erase("stats");
  EXPECT_EQ(l.dump(1), r.dump(1));
  // Tile calls reached the servers (which one: round_robin's choice, among
  // those connected). A call is logged just after its answer: wait a moment.
  auto tiles_logged = [&] { return (second.Logs() + server_->Logs()).find("tile=yes"); };
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (tiles_logged() == std::string::npos && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  EXPECT_NE(tiles_logged(), std::string::npos) << fan.err;
}

INSTANTIATE_TEST_SUITE_P(
    Flags, FanOutJsonTest,
    ::testing::Values("--claw-directions --triangle-details",
                      "--wall-frame --up 0,1,0 --resample 5um --crop -100um,100um,-100um,100um"));

TEST_F(RemoteCliTest, FanOutFlagsAreChecked) {
  const fs::path wall = WallFile(dir_.File("wall.xyz"), 10, 1);
  CommandRun r =
      Exec("analyze " + wall.string() + " --server " + address() + " --tile-points 5000");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--tile-points and --in-flight go with --fan-out"));
  r = Exec("analyze " + wall.string() + " --server " + address() + " --fan-out --tile-points 10");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--tile-points"));
  r = Exec("analyze " + wall.string() + " --server " + address() + " --fan-out --float");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--float does not go with --fan-out"));
}

TEST_F(RemoteCliTest, AnalyzeServerPrintsTheSummary) {
  const fs::path wall = WallFile(dir_.File("wall.xyz"), 20, 2);
  const CommandRun r = Exec("analyze " + wall.string() + " --server " + address() + " --units um");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("points read 400 (units um), analysed 400"));
  EXPECT_THAT(r.out, HasSubstr("drag (+0, -1, +0): "));
  EXPECT_THAT(r.out, HasSubstr("roughness: areal roughness, 400 samples"));
}

// A gridded XYZ file is read as organized by the client, which sends its
// width and height: the server analyses (and reports) the same grid, and
// resamples it bicubically as --local does.
TEST_F(RemoteCliTest, GriddedXyzFileIsOrganizedOnTheServerToo) {
  const fs::path wall = WallFile(dir_.File("wall.xyz"), 20, 2);
  for (const char* mode : {"--local", "--server"}) {
    SCOPED_TRACE(mode);
    const std::string where = std::string(mode) == "--local" ? "--local" : "--server " + address();
    CommandRun r =
        Exec("analyze " + wall.string() + " " + where + " --units um --no-roughness --json -");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    json doc = json::parse(r.out);
    EXPECT_EQ(doc["organized"], (json{{"width", 20}, {"height", 20}})) << doc["organized"];
    r = Exec("analyze " + wall.string() + " " + where +
             " --units um --no-roughness --resample 5um --json -");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    doc = json::parse(r.out);
    EXPECT_EQ(doc["resample"]["method"], "bicubic");
  }
}

TEST_F(RemoteCliTest, AnalyzeServerErrorsAreOneLineWithExitCodes) {
  const fs::path wall = WallFile(dir_.File("wall.xyz"), 10, 2);
  const std::string dead = test_support::UnusedLoopbackAddress();
  CommandRun r =
      Exec("analyze " + wall.string() + " --server " + dead + " --attempts 2 --deadline-s 5");
  EXPECT_EQ(r.exit_code, 6);
  EXPECT_THAT(
      r.err,
      MatchesRegex("grasp_client analyze: cannot reach server 127\\.0\\.0\\.1:[0-9]+: [^\n]*\n"));

  r = Exec("analyze " + dir_.File("missing.xyz") + " --server " + address());
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_THAT(r.err, HasSubstr("missing.xyz"));

  r = Exec("analyze " + wall.string() + " --server " + address() + " --theta-min 95");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--theta-min"));

  r = Exec("analyze " + wall.string() + " --server " + address() + " --local");
  EXPECT_EQ(r.exit_code, 2);

  // Errors of the analysis itself: the server's message, the exit code of --local.
  for (const char* crop : {"-1um,5um,-1um,3um" /* 1 point left */, "0,1um,0,1um" /* none */}) {
    const std::string tail = " --units um --crop " + std::string(crop);
    const CommandRun local = Exec("analyze " + wall.string() + " --local" + tail);
    r = Exec("analyze " + wall.string() + " --server " + address() + tail);
    EXPECT_NE(r.exit_code, 0);
    EXPECT_EQ(r.exit_code, local.exit_code) << crop << ": " << r.err << local.err;
    EXPECT_THAT(r.err, HasSubstr("server " + address() + ": "));
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1);
  }
}

using test_support::XyzMicrometres;

using test_support::kSmallClaw60Json;

// plan --fine-patch --server (PlanGrasp, decoded back with DecodePosePlan)
// prints what --local prints: the multi-scale scene of
// tests/core/claw/multiscale_planner_test.cc (a flat 1 mm claw-scale grid at
// 24 µm, a 97 x 97 texture patch at 4 µm in its middle).
TEST_F(RemoteCliTest, PlanWithAFinePatchOverServerPrintsWhatLocalPrints) {
  const MultiScaleFiles files = WriteMultiScaleFiles();
  const fs::path &wall = files.wall, &fine = files.fine, &claw = files.claw;
  const std::string flags =
      " --units um --threads 2 --top 12 --min-separation 0 "
      "--return-infeasible --claw " +
      claw.string() + " --fine-patch " + fine.string();
  const CommandRun local =
      Exec("plan " + wall.string() + " --local" + flags + " --json " + dir_.File("local.json"));
  ASSERT_EQ(local.exit_code, 0) << local.err;
  const CommandRun remote = Exec("plan " + wall.string() + " --server " + address() + flags +
                                 " --json " + dir_.File("remote.json"));
  ASSERT_EQ(remote.exit_code, 0) << remote.err;
  EXPECT_THAT(local.out, HasSubstr("1 fine patch (9409 points, "));
  EXPECT_EQ(remote.out, local.out);
  const json l = json::parse(ReadFile(dir_.File("local.json")));
  const json r = json::parse(ReadFile(dir_.File("remote.json")));
  EXPECT_EQ(r["fine_patches"], l["fine_patches"]);
  ASSERT_EQ(r["poses"].size(), l["poses"].size());
  for (std::size_t i = 0; i < l["poses"].size(); ++i) {
    const json& lp = l["poses"][i];
    const json& rp = r["poses"][i];
    EXPECT_EQ(rp["feasible_probability"], lp["feasible_probability"]) << i;
    for (std::size_t c = 0; c < 4; ++c) {
      for (std::size_t h = 0; h < lp["claws"][c]["hooks"].size(); ++h) {
        EXPECT_EQ(rp["claws"][c]["hooks"][h]["source"], lp["claws"][c]["hooks"][h]["source"]);
        EXPECT_EQ(rp["claws"][c]["hooks"][h]["catch_probability"],
                  lp["claws"][c]["hooks"][h]["catch_probability"]);
      }
    }
  }

  // A missing fine patch file is refused before any call, as with --local.
  const CommandRun missing = Exec("plan " + wall.string() + " --server " + address() +
                                  " --units um --fine-patch " + dir_.File("gone.xyz"));
  EXPECT_EQ(missing.exit_code, 3) << missing.err;
  EXPECT_THAT(missing.err, HasSubstr("gone.xyz"));
  // A patch the server refuses: its message, the exit code of --local.
  const fs::path far = dir_.File("far.xyz");
  PointPatch shifted = claw_test_walls::FineTexture(23, 40);
  for (Eigen::Vector3d& p : shifted.points) p.x() += 2e-3;
  std::ofstream(far) << XyzMicrometres(shifted);
  const std::string far_flags =
      " --units um --claw " + claw.string() + " --fine-patch " + far.string();
  const CommandRun far_local = Exec("plan " + wall.string() + " --local" + far_flags);
  const CommandRun far_remote =
      Exec("plan " + wall.string() + " --server " + address() + far_flags);
  EXPECT_EQ(far_local.exit_code, 3) << far_local.err;  // bad input, not usage
  EXPECT_EQ(far_remote.exit_code, far_local.exit_code) << far_remote.err << far_local.err;
  EXPECT_THAT(far_local.err,
              HasSubstr("fine_patches[0] ('" + far.string() + "'): points: x-y box"));
  EXPECT_THAT(far_remote.err, HasSubstr("server " + address() + ": "));
  EXPECT_THAT(far_remote.err,
              HasSubstr("analysis.fine_patches[0] ('" + far.string() + "'): points: x-y box"));
}

// The plan picture over --server is --local's, fine-patch insets with
// their graspable ground included, with and without the wall frame.
class RemotePlanSvgTest : public RemoteCliTest,
                          public ::testing::WithParamInterface<const char*> {};

TEST_P(RemotePlanSvgTest, PlanSvgWithAFinePatchEqualsLocal) {
  const MultiScaleFiles files = WriteMultiScaleFiles();
  const fs::path &wall = files.wall, &fine = files.fine, &claw = files.claw;
  const std::string flags = std::string(" --units um --threads 2 --top 3 --claw ") + claw.string() +
                            " --fine-patch " + fine.string() + " " + GetParam();
  const CommandRun local =
      Exec("plan " + wall.string() + " --local" + flags + " --svg " + dir_.File("local.svg"));
  ASSERT_EQ(local.exit_code, 0) << local.err;
  const CommandRun remote = Exec("plan " + wall.string() + " --server " + address() + flags +
                                 " --svg " + dir_.File("remote.svg"));
  ASSERT_EQ(remote.exit_code, 0) << remote.err;
  const std::string l = ReadFile(dir_.File("local.svg"));
  // The inset shows the patch's graspable ground (not only its heights).
  EXPECT_THAT(l, HasSubstr("class=\"fine-patch-inset\""));
  EXPECT_THAT(l, HasSubstr("class=\"inset-markers-0\""));
  EXPECT_EQ(ReadFile(dir_.File("remote.svg")), l);
}

INSTANTIATE_TEST_SUITE_P(Frames, RemotePlanSvgTest,
                         ::testing::Values("", "--wall-frame --up 0,1,0"));

TEST_F(RemoteCliTest, InfoAndHealthExitCodes) {
  CommandRun r = Exec("info --server " + address());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("workers 2, queue 8"));
  EXPECT_THAT(r.out, HasSubstr("theta_min 40 deg"));

  r = Exec("info --server " + address() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(json::parse(r.out)["worker_threads"], 2);

  r = Exec("health --server " + address());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.out, "SERVING\n");

  const std::string dead = test_support::UnusedLoopbackAddress();
  r = Exec("health --server " + dead + " --deadline-s 2 --attempts 2");
  EXPECT_EQ(r.exit_code, 6);
  EXPECT_THAT(r.err, HasSubstr("cannot reach server " + dead));
  r = Exec("info --server " + dead + " --deadline-s 2 --attempts 1");
  EXPECT_EQ(r.exit_code, 6);

  r = Exec("info");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_THAT(r.err, HasSubstr("--server"));
  r = Exec("health --server " + address() + " --bogus");
  EXPECT_EQ(r.exit_code, 2);
}

TEST_F(RemoteCliTest, HealthIsNotServingWhileTheServerShutsDown) {
  // A second server we may stop: during its grace period it reports NOT_SERVING
  // or refuses connections; either way health exits 6.
  test_support::ServerProcess server(GRASP_SERVER, {"--workers", "1"});
  ASSERT_TRUE(server.ok()) << server.error();
  EXPECT_EQ(Exec("health --server " + server.address()).exit_code, 0);
  server.SignalAndWait(SIGTERM, std::chrono::seconds(10));
  const CommandRun r = Exec("health --server " + server.address() + " --deadline-s 2 --attempts 1");
  EXPECT_EQ(r.exit_code, 6);
}

TEST_F(RemoteCliTest, RefusedTokenExitsNotAuthorised) {
  test_support::ServerProcess server(GRASP_SERVER, {"--token", "s3cret"});
  ASSERT_TRUE(server.ok()) << server.error();
  const fs::path wall = WallFile(dir_.File("wall.xyz"), 12, 3);
  const std::string base =
      "analyze " + wall.string() + " --units um --quiet --server " + server.address();
  const CommandRun none = Exec(base);
  EXPECT_EQ(none.exit_code, 7) << none.err;
  const CommandRun wrong = Exec(base + " --token nope");
  EXPECT_EQ(wrong.exit_code, 7) << wrong.err;
  EXPECT_EQ(Exec(base + " --token s3cret").exit_code, 0);
}

// The address and the token file from the environment, as a lab sets them
// once for every tool; the command line wins; --local wins over
// CLAWPLAN_SERVER; the token file is read as grasp_server reads it.
TEST_F(RemoteCliTest, ServerAndTokenFileComeFromTheEnvironment) {
  const fs::path token = dir_.File("token");
  std::ofstream(token) << "  s3cret\r\n\n";  // surrounding whitespace: dropped by both sides
  test_support::ServerProcess server(GRASP_SERVER, {"--token-file", token.string()});
  ASSERT_TRUE(server.ok()) << server.error();
  const fs::path wall = WallFile(dir_.File("wall.xyz"), 12, 3);
  auto run = [&](const std::string& env, const std::string& args) {
    return test_support::RunCommand(env + " '" + std::string(GRASP_CLIENT) + "' " + args);
  };
  const std::string env =
      "CLAWPLAN_SERVER=" + server.address() + " CLAWPLAN_TOKEN_FILE=" + token.string();
  const std::string analyze = "analyze " + wall.string() + " --units um --quiet";
  CommandRun r = run(env, analyze);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run(env, "info");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("auth"));
  r = run(env, "plan " + wall.string() + " --units um --quiet --top 1");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // --local runs here, whatever CLAWPLAN_SERVER says.
  r = run("CLAWPLAN_SERVER=127.0.0.1:1", analyze + " --local");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run("CLAWPLAN_SERVER=127.0.0.1:1", "plan " + wall.string() + " --units um --quiet --local");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  // The command line wins over the variables.
  r = run("CLAWPLAN_SERVER=127.0.0.1:1 CLAWPLAN_TOKEN_FILE=" + token.string(),
          analyze + " --server " + server.address());
  EXPECT_EQ(r.exit_code, 0) << r.err;
  r = run(env, analyze + " --token nope");
  EXPECT_EQ(r.exit_code, 7) << r.err;
  // A variable's bad file is named with the variable.
  r = run("CLAWPLAN_SERVER=" + server.address() + " CLAWPLAN_TOKEN_FILE=" + dir_.File("missing"),
          analyze);
  EXPECT_NE(r.exit_code, 0);
  EXPECT_THAT(r.err, HasSubstr("CLAWPLAN_TOKEN_FILE (--token-file)"));
  // No server anywhere: say how to give one.
  r = run("env -u CLAWPLAN_SERVER", analyze);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_THAT(r.err, HasSubstr("CLAWPLAN_SERVER"));
}

TEST_F(RemoteCliTest, BenchPrintsThroughputPercentilesAndStatusCounts) {
  const CommandRun r =
      Exec("bench --server " + address() + " --clients 2 --requests 3 --points 900 --no-roughness");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("2 clients x 3 requests, 900 points each (30 x 30 rough wall)"));
  EXPECT_THAT(r.out, MatchesRegex("(.|\n)*throughput [0-9.]+ requests/s(.|\n)*"));
  EXPECT_THAT(r.out, MatchesRegex("(.|\n)*p50 [0-9.]+ p95 [0-9.]+ p99 [0-9.]+(.|\n)*"));
  EXPECT_THAT(r.out, HasSubstr("status OK: 6"));

  const CommandRun usage = Exec("bench --server " + address() + " --clients 0");
  EXPECT_EQ(usage.exit_code, 2);
  EXPECT_THAT(usage.err, HasSubstr("--clients"));
}

TEST_F(RemoteCliTest, StreamSendsTheDirectorysScansInNameOrder) {
  const fs::path scans = dir_.File("scans");
  fs::create_directories(scans);
  // Not readable here: reported before anything is sent, so its line comes first.
  std::ofstream(scans / "a_broken.ply") << "not a ply file\n";
  WallFile(scans / "c_wall.xyz", 25, 1);
  WallFile(scans / "b_wall.xyz", 20, 2);
  std::ofstream(scans / "d_tiny.txt") << "0 0 0\n1 0 0\n";  // 2 points: refused by the server
  std::ofstream(scans / "notes.md") << "not a scan\n";      // ignored
  const CommandRun r = Exec("stream " + scans.string() + " --server " + address() +
                            " --units um --chunk-points 100 --json-dir " + dir_.File("json"));
  EXPECT_EQ(r.exit_code, 3) << r.err;  // the first failure is bad input
  std::vector<std::string> lines;
  std::istringstream in(r.out);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  ASSERT_EQ(lines.size(), 5u) << r.out;
  EXPECT_THAT(lines[0], MatchesRegex("\\[1\\] a_broken\\.ply: not sent: .*a_broken\\.ply.*"));
  EXPECT_THAT(
      lines[1],
      MatchesRegex(
          "\\[2\\] b_wall\\.xyz: 400 points, graspable \\(\\+0,-1,\\+0\\) [0-9]+; [0-9.]+ s"));
  EXPECT_THAT(lines[2], MatchesRegex("\\[3\\] c_wall\\.xyz: 625 points, .*"));
  EXPECT_THAT(lines[3], MatchesRegex("\\[4\\] d_tiny\\.txt: INVALID_ARGUMENT: .*2 points.*"));
  EXPECT_THAT(lines[4], HasSubstr("stream: 4 files, 3 sent, 3 answered, 2 failed"));
  EXPECT_EQ(json::parse(ReadFile(dir_.File("json/b_wall.xyz.json")))["points"], 400);

  const CommandRun empty = Exec("stream " + dir_.File("json") + " --server " + address());
  EXPECT_EQ(empty.exit_code, 3);
  EXPECT_THAT(empty.err, HasSubstr("no scan files"));
}

}  // namespace
}  // namespace clawplan
