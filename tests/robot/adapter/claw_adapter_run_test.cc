// ClawAdapter in process: Create's checks, and Run() with a
// SimulatedClawDriver over a real-time SimulatedPlant (no Modbus) against a
// real grasp_server subprocess: scan -> plan, grasp -> holding, status,
// release -> idle, end of input -> Run returns with its threads joined and
// "exit" as the last event; Stop() leaves a holding claw holding. Fine
// patches: a scan with its NAME.fine*.* files is planned as one multi-scale
// unit (the in-process planner's answer), the same scan alone as a single
// cloud; a fine patch that cannot be read or that the server refuses is the
// documented scan_error / plan error, and the adapter goes on.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <streambuf>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "api/plan_codec.h"
#include "clawplan/claw/claw_model_json.h"
#include "clawplan/claw/pose_planner.h"
#include "clawplan/discriminator/discriminator_3d.h"
#include "clawplan/io/scan_reader.h"
#include "clawplan/pipeline/analysis.h"
#include "clawplan/pipeline/fine_patches.h"
#include "clawplan/synth/synthetic_wall.h"
#include "clawplan/synth/two_scale_wall.h"
#include "cli/multiscale_plan_inputs.h"
#include "robot/adapter/claw_adapter.h"
#include "robot/controller/claw_controller_options.h"
#include "robot/driver/register_map.h"
#include "robot/sim/simulated_claw_driver.h"
#include "robot/sim/simulated_plant.h"
#include "support/server_process.h"
#include "support/temp_dir.h"

namespace clawplan::adapter {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;

// A command stream the test feeds line by line; reads block until a line
// comes or Close().
class LineFeed : public std::streambuf {
 public:
  void Push(const std::string& line) {
    std::lock_guard<std::mutex> lock(mu_);
    pending_ += line + "\n";
    cv_.notify_all();
  }
  void Close() {
    std::lock_guard<std::mutex> lock(mu_);
    closed_ = true;
    cv_.notify_all();
  }

 protected:
  int_type underflow() override {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [&] { return !pending_.empty() || closed_; });
    if (pending_.empty()) return traits_type::eof();
    buffer_.swap(pending_);
    pending_.clear();
    setg(buffer_.data(), buffer_.data(), buffer_.data() + buffer_.size());
    return traits_type::to_int_type(buffer_[0]);
  }

 private:
  std::mutex mu_;
  std::condition_variable cv_;
  std::string pending_;
  std::string buffer_;
  bool closed_ = false;
};

// The events of the sink, waited for.
class Events {
 public:
  ClawAdapter::EventSink Sink() {
    return [this](const json& j) {
      std::lock_guard<std::mutex> lock(mu_);
      events_.push_back(j);
      cv_.notify_all();
    };
  }
  // The first event from index `from` on that `pred` holds for.
  std::optional<json> WaitFor(const std::function<bool(const json&)>& pred,
                              std::chrono::milliseconds timeout, std::size_t from = 0) {
    std::unique_lock<std::mutex> lock(mu_);
    std::optional<json> found;
    cv_.wait_for(lock, timeout, [&] {
      for (std::size_t i = from; i < events_.size(); ++i) {
        if (pred(events_[i])) {
          found = events_[i];
          return true;
        }
      }
      return false;
    });
    return found;
  }
  std::optional<json> WaitState(const std::string& state, std::chrono::milliseconds timeout) {
    return WaitFor([&](const json& j) { return j["event"] == "state" && j["state"] == state; },
                   timeout);
  }
  std::vector<json> All() const {
    std::lock_guard<std::mutex> lock(mu_);
    return events_;
  }
  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mu_);
    return events_.size();
  }
  std::string Dump() const {
    std::string s;
    for (const json& j : All()) s += j.dump() + "\n";
    return s;
  }

 private:
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::vector<json> events_;
};

std::string WriteWall(const test_support::TempDir& dir) {
  RoughWallOptions o;
  o.nx = 60;
  o.ny = 60;
  o.seed = 7;
  const std::string path = dir.File("wall.xyz");
  EXPECT_TRUE(WriteXyz(path, MakeGaussianRoughWall(o)).ok());
  return path;
}

double MinPressure(const claw::SimulatedPlant& plant) {
  double m = 1e9;
  for (claw::Cylinder c : claw::kAllCylinders) m = std::min(m, plant.Read(c).pressure_kpa);
  return m;
}

TEST(ClawAdapterCreateTest, RefusesBadOptionsAndMissingFiles) {
  test_support::TempDir dir;
  claw::SimulatedPlant plant;
  auto driver = [&] { return std::make_unique<claw::SimulatedClawDriver>(&plant); };
  auto sink = [](const json&) {};
  ClawAdapter::Options o;
  o.server = "127.0.0.1:1";
  o.scans = dir.Write("wall.xyz", "0 0 0\n1 0 0\n0 1 0\n");
  EXPECT_TRUE(ClawAdapter::Create(o, driver(), sink).ok());
  EXPECT_EQ(ClawAdapter::Create(o, nullptr, sink).status().code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(ClawAdapter::Create(o, driver(), nullptr).status().code(),
            StatusCode::kInvalidArgument);
  ClawAdapter::Options bad = o;
  bad.tick_period = 0ms;
  Result<std::unique_ptr<ClawAdapter>> r = ClawAdapter::Create(bad, driver(), sink);
  EXPECT_EQ(r.status().code(), StatusCode::kInvalidArgument);
  EXPECT_NE(r.status().message().find("--tick-ms"), std::string::npos) << r.status().message();
  bad = o;
  bad.rate_hz = std::nan("");
  EXPECT_EQ(ClawAdapter::Create(bad, driver(), sink).status().code(), StatusCode::kInvalidArgument);
  bad = o;
  bad.scans = dir.File("missing.xyz");
  EXPECT_EQ(ClawAdapter::Create(bad, driver(), sink).status().code(), StatusCode::kNotFound);
  bad = o;
  bad.claw_file = dir.File("missing.json");
  EXPECT_EQ(ClawAdapter::Create(bad, driver(), sink).status().code(), StatusCode::kNotFound);
  bad.claw_file = dir.Write("claw.json", "{\"stroke_m\": ");
  EXPECT_EQ(ClawAdapter::Create(bad, driver(), sink).status().code(), StatusCode::kDataLoss);
}

// An adapter on the planner at `server`, scanning the test wall once, with
// a 10 ms tick, driving `plant` through a SimulatedClawDriver.
Result<std::unique_ptr<ClawAdapter>> AdapterOverPlant(const std::string& server,
                                                      const test_support::TempDir& dir,
                                                      claw::SimulatedPlant& plant, Events& events) {
  ClawAdapter::Options o;
  o.server = server;
  o.scans = WriteWall(dir);
  o.tick_period = 10ms;
  return ClawAdapter::Create(o, std::make_unique<claw::SimulatedClawDriver>(&plant), events.Sink());
}

TEST(ClawAdapterRunTest, ScanPlanGraspHoldReleaseThenEndOfInput) {
  test_support::TempDir dir;
  test_support::ServerProcess server(GRASP_SERVER, {});
  ASSERT_TRUE(server.ok()) << server.error();
  claw::SimulatedPlant plant;
  ASSERT_TRUE(plant.StartRealTime(5ms, 1.0).ok());

  Events events;
  Result<std::unique_ptr<ClawAdapter>> adapter =
      AdapterOverPlant(server.address(), dir, plant, events);
  ASSERT_TRUE(adapter.ok()) << adapter.status().ToString();
  LineFeed feed;
  std::istream commands(&feed);
  Status run_status = Internal("not returned");
  std::thread run([&] { run_status = (*adapter)->Run(commands); });

  std::optional<json> plan =
      events.WaitFor([](const json& j) { return j["event"] == "plan"; }, 60s);
  ASSERT_TRUE(plan) << events.Dump() << server.Logs();
  EXPECT_EQ((*plan)["sequence_id"], 1);
  EXPECT_FALSE(plan->contains("error")) << plan->dump();
  EXPECT_TRUE(events.WaitFor([](const json& j) { return j["event"] == "scan"; }, 0ms));

  feed.Push(R"({"command":"grasp"})");
  ASSERT_TRUE(events.WaitState("pressurising", 5s)) << events.Dump();
  ASSERT_TRUE(events.WaitState("holding", 10s)) << events.Dump();
  // Holding was entered with every cylinder read at >= set-point -
  // tolerance (390 kPa) through registers that round to whole counts, and
  // since then the plant may have leaked a little: what holding promises
  // is the band above set-point - hysteresis (375 kPa), which the
  // controller refills from (ASan once saw 389.952 here).
  const claw_control::ClawControllerOptions controller;
  EXPECT_GE(MinPressure(plant), controller.setpoint_kpa - controller.hysteresis_kpa);
  EXPECT_GE(MinPressure(plant), controller.min_hold_kpa);

  const std::size_t before_status = events.size();
  feed.Push(R"({"command":"status"})");
  std::optional<json> status =
      events.WaitFor([](const json& j) { return j["event"] == "status"; }, 5s, before_status);
  ASSERT_TRUE(status) << events.Dump();
  EXPECT_EQ((*status)["state"], "holding");
  EXPECT_EQ((*status)["modbus_up"], true);
  EXPECT_EQ((*status)["unanswered_patches"], 0);
  ASSERT_EQ((*status)["pressures_kpa"].size(), 4u);
  for (const json& p : (*status)["pressures_kpa"]) {
    EXPECT_GE(p.get<double>(), controller.setpoint_kpa - controller.hysteresis_kpa);
  }

  feed.Push(R"({"command":"release","other_claws_holding":true})");
  ASSERT_TRUE(events.WaitState("releasing", 5s)) << events.Dump();
  ASSERT_TRUE(events.WaitState("idle", 10s)) << events.Dump();
  // Idle once every reading is <= 20 kPa; a reading is the pressure rounded
  // to the register's 0.1 kPa (register_map.h), so the plant may sit up to
  // half a count above it (20.0117 kPa was seen).
  EXPECT_LE(MinPressure(plant), 20.0 + 0.5 * claw::registers::kPressureKpaPerCount);

  feed.Close();
  run.join();  // Run returned: its threads are joined
  EXPECT_TRUE(run_status.ok()) << run_status.ToString();
  const std::vector<json> all = events.All();
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.front()["event"], "started");
  EXPECT_EQ(all.back()["event"], "exit") << events.Dump();
  EXPECT_EQ(all.back()["state"], "idle");
  // No vent was opened but by the release, no plan event came twice.
  int plans = 0;
  for (const json& j : all) plans += j["event"] == "plan";
  EXPECT_EQ(plans, 1);
  // Nothing runs any more: no event after Run returned.
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(events.size(), all.size());
  EXPECT_EQ((*adapter)->Run(commands).code(), StatusCode::kInternal);  // once only
  plant.StopRealTime();
}

// Stop() with the planner unreachable (the streamer in its backoff) and the
// claw holding: Run returns promptly, the claw keeps holding.
TEST(ClawAdapterRunTest, StopLeavesAHoldingClawHolding) {
  test_support::TempDir dir;
  claw::SimulatedPlant plant;
  ASSERT_TRUE(plant.StartRealTime(5ms, 1.0).ok());
  Events events;
  Result<std::unique_ptr<ClawAdapter>> adapter =
      AdapterOverPlant("127.0.0.1:1", dir, plant, events);  // nothing listens there
  ASSERT_TRUE(adapter.ok()) << adapter.status().ToString();
  LineFeed feed;
  std::istream commands(&feed);
  std::thread run([&] { EXPECT_TRUE((*adapter)->Run(commands).ok()); });
  feed.Push(R"({"command":"grasp"})");
  ASSERT_TRUE(events.WaitState("holding", 10s)) << events.Dump();
  ASSERT_TRUE(events.WaitFor(
      [](const json& j) {
        return j["event"] == "link" && j["link"] == "planner" && j["up"] == false;
      },
      10s))
      << events.Dump();

  const auto t0 = std::chrono::steady_clock::now();
  (*adapter)->Stop();
  feed.Push("");  // the blocking read returns; Run sees the stop
  run.join();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 3s);
  const std::vector<json> all = events.All();
  EXPECT_EQ(all.back()["event"], "exit") << events.Dump();
  EXPECT_EQ(all.back()["state"], "holding");
  EXPECT_EQ(all.back()["unanswered_patches"], 1);  // the scan, never answered
  std::this_thread::sleep_for(300ms);              // nothing vents after Run
  EXPECT_GE(MinPressure(plant), 370.0);
  adapter->reset();
  EXPECT_GE(MinPressure(plant), 370.0);
  plant.StopRealTime();
}

// --- Fine patches: a scan and its NAME.fine*.* files, one planning unit ---

// A two-scale wall for the multi-scale claw (kSmallClaw60Json: SmallClaw
// with a 60 µm stroke, tip radius r = 10 µm). The claw-scale scan is a
// 41 x 41 grid at 24 µm (a 0.96 mm square centred on 0; MakeGaussianRoughWall,
// RMS 10 µm, correlation 200 µm): no two of its points lie within 2 r, so
// alone it resolves no contact. The fine patch is MakeFinePatch of it: its
// bicubic surface plus a 7 µm texture on a 4 µm grid, 76 x 76 points, the
// 0.3 mm square around (0, -80 µm), where the lower arm of a claw centred
// on the scan lies. The best pose on them (centres every 24 µm) has one
// hook exact on the patch and eleven estimated, P(feasible) 0.64.
struct TwoScaleScan {
  PointPatch scan;
  PointPatch fine;
};

TwoScaleScan MakeTwoScaleScan() {
  RoughWallOptions macro;
  macro.nx = macro.ny = 41;
  macro.spacing_m = 24e-6;
  macro.rms_height_m = 10e-6;
  macro.correlation_length_m = 200e-6;
  macro.seed = 6;
  TwoScaleScan w;
  w.scan = MakeGaussianRoughWall(macro);
  FinePatchOptions fine;
  fine.x_min_m = -150e-6;
  fine.x_max_m = 150e-6;
  fine.y_min_m = -80e-6 - 150e-6;
  fine.y_max_m = -80e-6 + 150e-6;
  fine.spacing_m = 4e-6;
  fine.texture.seed = 6;
  Result<PointPatch> patch = MakeFinePatch(w.scan, fine);
  EXPECT_TRUE(patch.ok()) << patch.status().ToString();
  if (patch.ok()) w.fine = std::move(patch).value();
  return w;
}

// A fresh directory DIR/`name` for --scans.
std::string ScanDir(const test_support::TempDir& dir, const std::string& name) {
  const std::string path = dir.File(name);
  std::error_code ec;
  EXPECT_TRUE(std::filesystem::create_directory(path, ec)) << path << ": " << ec.message();
  return path;
}

// What one run of the adapter over a scan directory gave.
struct PlanningRun {
  bool answered = false;     // the plan event of the last sequence id came
  Status status;             // Run()'s
  std::vector<json> events;  // every event, in order
  std::string dump;          // the same, one per line (for messages)
  std::string logs;          // the server's
};

// Runs an adapter over the scan directory `scans` against a grasp_server
// of its own (paced at 1000 Hz: the planner's answers are the only wait),
// planning for the claw of `claw_file` with centres every `step` (the best
// pose only, other search parameters the server's) and driving a plant that
// is never stepped (these runs only plan), until the plan event of
// `last_sequence_id` (two minutes at most); then ends its input and waits
// for Run() to return.
PlanningRun RunPlanningAdapter(const std::string& scans, const std::string& claw_file, double step,
                               int last_sequence_id) {
  PlanningRun r;
  test_support::ServerProcess server(GRASP_SERVER, {});
  if (!server.ok()) {
    r.status = Internal("no server: " + server.error());
    return r;
  }
  ClawAdapter::Options o;
  o.server = server.address();
  o.scans = scans;
  o.rate_hz = 1000;
  o.claw_file = claw_file;
  o.position_step_m = step;
  o.tick_period = 10ms;
  claw::SimulatedPlant plant;
  Events events;
  Result<std::unique_ptr<ClawAdapter>> adapter =
      ClawAdapter::Create(o, std::make_unique<claw::SimulatedClawDriver>(&plant), events.Sink());
  if (!adapter.ok()) {
    r.status = adapter.status();
    return r;
  }
  LineFeed feed;
  std::istream commands(&feed);
  std::thread run([&] { r.status = (*adapter)->Run(commands); });
  r.answered = events
                   .WaitFor(
                       [&](const json& j) {
                         return j["event"] == "plan" && j["sequence_id"] == last_sequence_id;
                       },
                       120s)
                   .has_value();
  feed.Close();
  run.join();
  r.events = events.All();
  r.dump = events.Dump();
  r.logs = server.Logs();
  return r;
}

// The events of `all` named `event`, in order.
std::vector<json> EventsNamed(const std::vector<json>& all, const std::string& event) {
  std::vector<json> found;
  for (const json& j : all) {
    if (j["event"] == event) found.push_back(j);
  }
  return found;
}

// The events of `all` named `event` whose `key` is `value`, in order.
std::vector<json> EventsWith(const std::vector<json>& all, const std::string& event,
                             const std::string& key, const json& value) {
  std::vector<json> found;
  for (const json& j : EventsNamed(all, event)) {
    if (j.contains(key) && j[key] == value) found.push_back(j);
  }
  return found;
}

// The string `j`, or its JSON text when it is not a string (a field of the
// wrong type or missing then fails the comparison instead of throwing).
std::string TextOf(const json& j) { return j.is_string() ? j.get<std::string>() : j.dump(); }

// The server's log line of patch `sequence_id` of a StreamAnalyze call
// ("" when there is none).
std::string StreamLogLine(const std::string& logs, int sequence_id) {
  std::istringstream lines(logs);
  const std::string seq = " seq=" + std::to_string(sequence_id) + " ";
  for (std::string line; std::getline(lines, line);) {
    if (line.find("rpc=StreamAnalyze") != std::string::npos &&
        line.find(seq) != std::string::npos) {
      return line;
    }
  }
  return "";
}

// What the adapter's server plans for the scan file `scan` and the fine
// patch files `fine`, in this process: the files read as the adapter reads
// them (metres), the analysis it asks for (the claw's four drag
// directions, nothing else), the fine patches named by their file names and
// placed on the analysed cloud, and PlanClawPoses on the scene with the
// claw of `claw_file` as the server decodes it and the search the adapter
// sends (top 1, centres every `step`). `origin`: the analysed cloud's, to
// which the plan's coordinates are relative.
Result<PosePlan> PlanInProcess(const std::string& scan, const std::vector<std::string>& fine,
                               const std::string& claw_file, double step, Eigen::Vector3d* origin) {
  Result<PointPatch> patch = ReadScan(scan);
  if (!patch.ok()) return patch.status();
  std::vector<NamedFinePatch> patches;
  for (const std::string& f : fine) {
    Result<PointPatch> p = ReadScan(f);
    if (!p.ok()) return p.status();
    patches.push_back({std::filesystem::path(f).filename().string(), std::move(p).value()});
  }
  Result<ClawModel> file_claw = ReadClawModelFile(claw_file);
  if (!file_claw.ok()) return file_claw.status();
  Result<ClawModel> claw = api::DecodeClawModel(api::EncodeClawModel(*file_claw));
  if (!claw.ok()) return claw.status();

  AnalysisOptions analysis;
  analysis.discriminator.drag_directions = ClawDragDirections();
  analysis.compute_roughness = false;  // no part of the plan
  Result<AnalysisReport> report = RunAnalysis(std::move(patch).value(), analysis);
  if (!report.ok()) return report.status();
  CLAWPLAN_RETURN_IF_ERROR(PlaceFinePatches(*report, patches));
  *origin = report->analysed.origin;
  // The server reuses the analysis's contacts when they are the planner's.
  const bool reuse = analysis.discriminator.hook_radius_m == claw->hook_tip_radius_m;
  PosePlannerOptions search;
  search.top_k = 1;
  search.position_step_m = step;
  search.discriminator_tolerance = analysis.discriminator.tolerance;
  return PlanClawPoses(MakePlanningScene(*report, patches, reuse), *claw, search);
}

// The plan event's pose is the in-process planner's best pose, exactly.
void ExpectPoseIs(const json& event_pose, const ClawPose& pose, const Eigen::Vector3d& origin) {
  for (const char* key :
       {"x_m", "y_m", "yaw_deg", "feasible", "claws_catching", "caught_hooks", "holding_force_n",
        "feasible_probability", "estimated_hooks", "infeasible_reason"}) {
    ASSERT_TRUE(event_pose.contains(key)) << key << " missing: " << event_pose.dump();
  }
  EXPECT_EQ(event_pose["x_m"].get<double>(), origin.x() + pose.x_m);
  EXPECT_EQ(event_pose["y_m"].get<double>(), origin.y() + pose.y_m);
  EXPECT_EQ(DegToRad(event_pose["yaw_deg"].get<double>()), pose.yaw_rad);
  EXPECT_EQ(event_pose["feasible"], pose.feasible);
  EXPECT_EQ(event_pose["claws_catching"], pose.claws_catching);
  EXPECT_EQ(event_pose["caught_hooks"], pose.caught_hooks);
  EXPECT_EQ(event_pose["holding_force_n"].get<double>(), pose.holding.holding_force_n);
  EXPECT_EQ(event_pose["feasible_probability"].get<double>(), pose.feasible_probability);
  EXPECT_EQ(event_pose["estimated_hooks"], pose.estimated_hooks);
  EXPECT_EQ(event_pose["infeasible_reason"], pose.infeasible_reason);
}

constexpr double kFinePlanStep = 24e-6;  // 41 x 41 centres: one per claw-scale point

// DIR/lone.xyz is the claw-scale scan alone, DIR/wall.xyz the same scan with
// DIR/wall.fine1.xyz beside it: the adapter sends the first as one cloud
// and the second with its fine patch as one unit. The plan it acts on for
// wall.xyz is the multi-scale one, exactly the in-process planner's (hooks
// exact on the patch, estimated by the catch model elsewhere); for lone.xyz
// the single-cloud answer: no pose, no hook estimated.
TEST(ClawAdapterRunTest, AScanWithAFinePatchIsPlannedAsOneMultiScaleUnit) {
  test_support::TempDir dir;
  const TwoScaleScan wall = MakeTwoScaleScan();
  ASSERT_FALSE(wall.fine.points.empty());
  const std::string scans = ScanDir(dir, "scans");
  const std::string lone = scans + "/lone.xyz";
  const std::string scan = scans + "/wall.xyz";
  const std::string fine = scans + "/wall.fine1.xyz";
  ASSERT_TRUE(WriteXyz(lone, wall.scan).ok());
  ASSERT_TRUE(WriteXyz(scan, wall.scan).ok());
  ASSERT_TRUE(WriteXyz(fine, wall.fine).ok());
  const std::string claw = dir.Write("claw.json", test_support::kSmallClaw60Json);

  PlanningRun r = RunPlanningAdapter(scans, claw, kFinePlanStep, 2);
  ASSERT_TRUE(r.answered) << r.status.ToString() << "\n" << r.dump << r.logs;
  EXPECT_TRUE(r.status.ok()) << r.status.ToString();
  std::vector<json>& all = r.events;
  EXPECT_EQ(all.back()["event"], "exit") << r.dump;
  EXPECT_EQ(all.back()["unanswered_patches"], 0);

  // Two scans in name order, the fine patch none of its own.
  std::vector<json> scanned = EventsNamed(all, "scan");
  ASSERT_EQ(scanned.size(), 2u) << r.dump;
  EXPECT_EQ(scanned[0]["file"], lone);
  EXPECT_EQ(scanned[0]["fine_patches"], 0);
  EXPECT_EQ(scanned[1]["file"], scan);
  EXPECT_EQ(scanned[1]["sequence_id"], 2);
  EXPECT_EQ(scanned[1]["points"], wall.scan.size());
  EXPECT_EQ(scanned[1]["fine_patches"], 1);
  EXPECT_TRUE(EventsNamed(all, "scan_error").empty()) << r.dump;

  // The multi-scale unit: the server planned with the patch, and the pose
  // the adapter reports is the in-process planner's best, hooks estimated.
  std::vector<json> multi = EventsWith(all, "plan", "sequence_id", 2);
  ASSERT_EQ(multi.size(), 1u) << r.dump;
  EXPECT_EQ(multi[0]["file"], scan);
  ASSERT_FALSE(multi[0].contains("error")) << multi[0].dump();
  EXPECT_NE(StreamLogLine(r.logs, 2).find(" fine_patches=1 "), std::string::npos) << r.logs;
  Eigen::Vector3d origin;
  Result<PosePlan> local = PlanInProcess(scan, {fine}, claw, kFinePlanStep, &origin);
  ASSERT_TRUE(local.ok()) << local.status().ToString();
  EXPECT_EQ(local->summary.fine_patches, 1u);
  ASSERT_EQ(local->poses.size(), 1u) << local->summary.reason;
  const ClawPose& best = local->poses[0];
  ASSERT_EQ(multi[0]["poses"].size(), 1u) << multi[0].dump();
  ExpectPoseIs(multi[0]["poses"][0], best, origin);
  EXPECT_EQ(multi[0]["no_pose_reason"], "");
  EXPECT_EQ(multi[0]["poses"][0]["feasible"], true) << multi[0].dump();
  EXPECT_GT(multi[0]["poses"][0]["estimated_hooks"], 0) << multi[0].dump();
  // An estimate (a plan of the scan alone is exact: P is 0 or 1), above
  // the server's threshold 0.5.
  EXPECT_GE(multi[0]["poses"][0]["feasible_probability"], 0.5) << multi[0].dump();
  EXPECT_LT(multi[0]["poses"][0]["feasible_probability"], 1.0) << multi[0].dump();
  // That pose's hooks: exact on the fine patch, estimated elsewhere.
  std::set<CatchSource> sources;
  for (const SecondaryClawResult& c : best.claws) {
    for (const HookResult& h : c.hooks) sources.insert(h.source);
  }
  EXPECT_EQ(sources, (std::set<CatchSource>{CatchSource::kFinePatch, CatchSource::kModel}));

  // The same scan alone: the single-cloud answer. The 24 µm scan holds no
  // contact, so there is no pose (and no hook to estimate).
  std::vector<json> single = EventsWith(all, "plan", "sequence_id", 1);
  ASSERT_EQ(single.size(), 1u) << r.dump;
  EXPECT_EQ(single[0]["file"], lone);
  ASSERT_FALSE(single[0].contains("error")) << single[0].dump();
  EXPECT_NE(StreamLogLine(r.logs, 1).find(" fine_patches=0 "), std::string::npos) << r.logs;
  Result<PosePlan> alone = PlanInProcess(lone, {}, claw, kFinePlanStep, &origin);
  ASSERT_TRUE(alone.ok()) << alone.status().ToString();
  EXPECT_TRUE(alone->poses.empty());
  EXPECT_TRUE(single[0]["poses"].empty()) << single[0].dump();
  EXPECT_EQ(single[0]["no_pose_reason"], alone->summary.reason);
  EXPECT_NE(TextOf(single[0]["no_pose_reason"]).find("no graspable"), std::string::npos)
      << single[0].dump();
}

// Bad fine patches, in name order: cut.xyz's cannot be read (a scan_error
// naming it; the unit is not sent and uses no sequence id), far.xyz's lies
// outside its scan (sent; the server refuses the unit: the plan event's
// error, INVALID_ARGUMENT naming the patch). Neither stops the adapter:
// lone.xyz after them is planned, and Run ends as usual.
TEST(ClawAdapterRunTest, BadFinePatchesAreAScanErrorOrAPlanErrorNamingThem) {
  test_support::TempDir dir;
  const TwoScaleScan wall = MakeTwoScaleScan();
  ASSERT_FALSE(wall.fine.points.empty());
  const std::string scans = ScanDir(dir, "scans");
  const std::string cut = scans + "/cut.xyz";
  const std::string cut_fine = dir.Write("scans/cut.fine1.xyz", "0 0 0\n1e-6 0 0\nnan 1e-6 0\n");
  const std::string far = scans + "/far.xyz";
  const std::string far_fine = scans + "/far.fine1.xyz";
  const std::string lone = scans + "/lone.xyz";
  PointPatch shifted = wall.fine;  // 1 mm to the right: beyond the scan's x <= 0.48 mm
  for (Eigen::Vector3d& p : shifted.points) p.x() += 1e-3;
  for (const std::string& s : {cut, far, lone}) ASSERT_TRUE(WriteXyz(s, wall.scan).ok());
  ASSERT_TRUE(WriteXyz(far_fine, shifted).ok());
  const std::string claw = dir.Write("claw.json", test_support::kSmallClaw60Json);

  PlanningRun r = RunPlanningAdapter(scans, claw, kFinePlanStep, 2);
  ASSERT_TRUE(r.answered) << r.status.ToString() << "\n" << r.dump << r.logs;
  EXPECT_TRUE(r.status.ok()) << r.status.ToString();
  std::vector<json>& all = r.events;
  EXPECT_EQ(all.back()["event"], "exit") << r.dump;
  EXPECT_EQ(all.back()["unanswered_patches"], 0);

  // cut.xyz: one scan_error, for its fine patch; no scan event, no plan.
  std::vector<json> errors = EventsNamed(all, "scan_error");
  ASSERT_EQ(errors.size(), 1u) << r.dump;
  EXPECT_EQ(errors[0]["file"], cut_fine);
  EXPECT_NE(TextOf(errors[0]["error"]).find(cut_fine + ":3: point 2 has a non-finite coordinate"),
            std::string::npos)
      << errors[0].dump();
  EXPECT_TRUE(EventsWith(all, "scan", "file", cut).empty()) << r.dump;
  EXPECT_TRUE(EventsWith(all, "plan", "file", cut).empty()) << r.dump;

  // far.xyz: sent with its patch as sequence 1 and refused, naming the patch.
  std::vector<json> far_scan = EventsWith(all, "scan", "file", far);
  ASSERT_EQ(far_scan.size(), 1u) << r.dump;
  EXPECT_EQ(far_scan[0]["sequence_id"], 1);
  EXPECT_EQ(far_scan[0]["fine_patches"], 1);
  std::vector<json> refused = EventsWith(all, "plan", "sequence_id", 1);
  ASSERT_EQ(refused.size(), 1u) << r.dump;
  EXPECT_EQ(refused[0]["file"], far);
  ASSERT_TRUE(refused[0].contains("error")) << refused[0].dump();
  EXPECT_EQ(refused[0]["error"]["code"], 3) << refused[0].dump();  // INVALID_ARGUMENT
  const std::string message = TextOf(refused[0]["error"]["message"]);
  EXPECT_EQ(message.rfind("fine_patches[0] ('far.fine1.xyz'): points: x-y box", 0), 0u) << message;
  EXPECT_NE(message.find("not inside the claw-scale scan"), std::string::npos) << message;
  EXPECT_TRUE(refused[0]["poses"].empty());

  // lone.xyz: planned after them.
  std::vector<json> after = EventsWith(all, "plan", "sequence_id", 2);
  ASSERT_EQ(after.size(), 1u) << r.dump;
  EXPECT_EQ(after[0]["file"], lone);
  EXPECT_FALSE(after[0].contains("error")) << after[0].dump();
}

}  // namespace
}  // namespace clawplan::adapter
