// ClawAdapter in process: Create's checks, and Run() with a
// SimulatedClawDriver over a real-time SimulatedPlant (no Modbus) against a
// real grasp_server subprocess: scan -> plan, grasp -> holding, status,
// release -> idle, end of input -> Run returns with its threads joined and
// "exit" as the last event; Stop() leaves a holding claw holding.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <sstream>
#include <streambuf>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "clawplan/io/scan_reader.h"
#include "clawplan/synth/synthetic_wall.h"
#include "robot/adapter/claw_adapter.h"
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
  EXPECT_GE(MinPressure(plant), 390.0);

  const std::size_t before_status = events.size();
  feed.Push(R"({"command":"status"})");
  std::optional<json> status =
      events.WaitFor([](const json& j) { return j["event"] == "status"; }, 5s, before_status);
  ASSERT_TRUE(status) << events.Dump();
  EXPECT_EQ((*status)["state"], "holding");
  EXPECT_EQ((*status)["modbus_up"], true);
  EXPECT_EQ((*status)["unanswered_patches"], 0);
  ASSERT_EQ((*status)["pressures_kpa"].size(), 4u);
  for (const json& p : (*status)["pressures_kpa"]) EXPECT_GE(p.get<double>(), 390.0);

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

}  // namespace
}  // namespace clawplan::adapter
