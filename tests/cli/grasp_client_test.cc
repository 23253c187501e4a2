// End-to-end tests of `grasp_client analyze --local`: the real binary, real
// files, exit codes and messages, and JSON equal to the library's answer.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "clawplan/io/scan_reader.h"
#include "clawplan/pipeline/analysis.h"
#include "clawplan/synth/synthetic_wall.h"
#include "cli/multiscale_plan_inputs.h"
#include "core/claw/claw_test_walls.h"
#include "support/command_run.h"
#include "support/temp_dir.h"

namespace clawplan {
namespace {

namespace fs = std::filesystem;
using test_support::CommandRun;
using test_support::ReadFile;
using ::testing::HasSubstr;

class GraspClientTest : public ::testing::Test {
 protected:
  // grasp_client `args`.
  CommandRun Exec(const std::string& args) const {
    return test_support::RunCommand(std::string(GRASP_CLIENT) + " " + args);
  }

  // A 30 x 30 rough wall at 4 µm, written as XYZ in micrometres.
  fs::path RoughWallFile() {
    RoughWallOptions o;
    o.nx = o.ny = 30;
    o.seed = 11;
    const PointPatch wall = MakeGaussianRoughWall(o);
    std::ostringstream s;
    s.precision(17);
    s << "Exported selected points by TYScan 2012\n";
    for (const auto& p : wall.points)
      s << p.x() * 1e6 << " " << p.y() * 1e6 << " " << p.z() * 1e6 << "\n";
    return dir_.Write("wall.xyz", s.str());
  }

  const test_support::TempDir dir_;
};

TEST_F(GraspClientTest, JsonEqualsTheLibraryAnswer) {
  const fs::path wall = RoughWallFile();
  const fs::path json = dir_.File("out.json");
  const CommandRun r = Exec("analyze " + wall.string() +
                            " --local --units um --claw-directions --json " + json.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("graspable points"));
  const nlohmann::json doc = nlohmann::json::parse(ReadFile(json));

  ScanReadOptions read;
  read.units = LengthUnit::kMicrometre;
  Result<PointPatch> patch = ReadScan(wall.string(), read);
  ASSERT_TRUE(patch.ok());
  AnalysisOptions options;
  options.discriminator.drag_directions = ClawDragDirections();
  Result<AnalysisReport> report = RunAnalysis(*patch, options);
  ASSERT_TRUE(report.ok());

  EXPECT_EQ(doc["points"], 900);
  EXPECT_EQ(doc["contactable_triangle_count"],
            report->discrimination.summary.contactable_triangles);
  ASSERT_EQ(doc["directions"].size(), 4u);
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& dir = report->discrimination.directions[k];
    EXPECT_EQ(doc["directions"][k]["graspable_point_indices"].get<std::vector<std::uint32_t>>(),
              dir.graspable_points);
    const auto tris = doc["directions"][k]["graspable_triangles"]
                          .get<std::vector<std::array<std::uint32_t, 3>>>();
    ASSERT_EQ(tris.size(), dir.graspable_triangles.size());
    for (std::size_t i = 0; i < tris.size(); ++i)
      EXPECT_EQ(tris[i], dir.graspable_triangles[i].triangle);
    EXPECT_TRUE(std::is_sorted(tris.begin(), tris.end()));
  }
  EXPECT_GT(doc["directions"][0]["graspable_point_count"].get<int>(), 0);
  EXPECT_TRUE(doc["roughness"].is_object());
  EXPECT_GT(doc["roughness"]["Sq_m"].get<double>(), 0);
  EXPECT_TRUE(doc["timing_s"]["total"].is_number());
}

TEST_F(GraspClientTest, HookRadiusAcceptsEveryNotation) {
  const fs::path wall = RoughWallFile();
  for (const char* r : {"10um", "0.01mm", "1e-5", "10µm"}) {
    const CommandRun run = Exec("analyze " + wall.string() +
                                " --local --units um --no-roughness "
                                "--json - --hook-radius " +
                                r);
    ASSERT_EQ(run.exit_code, 0) << r << ": " << run.err;
    const auto doc = nlohmann::json::parse(run.out);
    EXPECT_NEAR(doc["parameters"]["hook_radius_m"].get<double>(), 1e-5, 1e-18) << r;
  }
}

TEST_F(GraspClientTest, DropNonFiniteCountsTheDroppedPoints) {
  std::string text = ReadFile(RoughWallFile().string());
  text += "nan nan nan\n1 inf 2\n";
  const fs::path wall = dir_.Write("holes.xyz", text);
  const CommandRun refused = Exec("analyze " + wall.string() + " --local --units um --quiet");
  EXPECT_EQ(refused.exit_code, 3) << refused.err;
  EXPECT_THAT(refused.err, HasSubstr("point 900 has a non-finite coordinate"));
  const CommandRun r = Exec("analyze " + wall.string() +
                            " --local --units um --no-roughness --drop-non-finite --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["input"]["dropped_non_finite_points"].get<int>(), 2);
  EXPECT_EQ(doc["input"]["points_read"].get<int>(), 900);
  EXPECT_EQ(doc["points"].get<int>(), 900);
  const CommandRun text_out =
      Exec("analyze " + wall.string() + " --local --units um --no-roughness --drop-non-finite");
  ASSERT_EQ(text_out.exit_code, 0) << text_out.err;
  EXPECT_THAT(text_out.out, HasSubstr("points read 900 (units um), 2 non-finite dropped"));
  const CommandRun plain =
      Exec("analyze " + RoughWallFile().string() + " --local --units um --no-roughness --json -");
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_EQ(nlohmann::json::parse(plain.out)["input"]["dropped_non_finite_points"].get<int>(), 0);
}

TEST_F(GraspClientTest, DumpPointsWritesTheAnalysedCloud) {
  const fs::path wall = RoughWallFile();
  const fs::path dump = dir_.File("analysed.xyz");
  const CommandRun r =
      Exec("analyze " + wall.string() +
           " --local --units um --quiet --resample 5um --dump-points " + dump.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty());
  Result<PointPatch> analysed = ReadScan(dump.string());
  ASSERT_TRUE(analysed.ok()) << analysed.status().ToString();
  // 116 µm span at 5 µm: 24 x 24 nodes (resampled, not the 900 points read).
  EXPECT_GT(analysed->size(), 400u);
  EXPECT_NE(analysed->size(), 900u);
}

TEST_F(GraspClientTest, SvgAndPlyShowTheAnalysedCloud) {
  const fs::path wall = RoughWallFile();
  const fs::path svg = dir_.File("wall.svg"), ply = dir_.File("wall.ply");
  const CommandRun r = Exec("analyze " + wall.string() +
                            " --local --units um --quiet "
                            "--claw-directions --svg " +
                            svg.string() + " --ply " + ply.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string text = ReadFile(svg);
  EXPECT_EQ(text.rfind("<svg", 0), 0u);
  EXPECT_THAT(text, HasSubstr("drag (0,-1,0)"));
  Result<PointPatch> cloud = ReadScan(ply.string());
  ASSERT_TRUE(cloud.ok()) << cloud.status().ToString();
  EXPECT_EQ(cloud->size(), 900u);
  const CommandRun bad = Exec("analyze " + wall.string() + " --local --units um --svg " +
                              dir_.File("no/such/dir/x.svg"));
  EXPECT_NE(bad.exit_code, 0);
  EXPECT_THAT(bad.err, HasSubstr("x.svg"));
}

// `grasp_client synth` writes a regular grid as XYZ; read back, it is
// organized again: `organized` reports its shape and resampling is bicubic.
// With x, y jitter it is scattered data.
TEST_F(GraspClientTest, SynthFileIsAnalysedAsAnOrganizedGrid) {
  const std::string wall = dir_.File("synth.xyz");
  CommandRun r = Exec("synth " + wall + " --nx 24 --ny 18 --seed 3");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = Exec("analyze " + wall + " --local --no-roughness --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  nlohmann::json doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["organized"], (nlohmann::json{{"width", 24}, {"height", 18}})) << doc["organized"];
  r = Exec("analyze " + wall + " --local --no-roughness --resample 5um --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["resample"]["method"], "bicubic");

  const std::string jittered = dir_.File("jittered.xyz");
  r = Exec("synth " + jittered + " --nx 24 --ny 18 --seed 3 --jitter 0.4um");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = Exec("analyze " + jittered + " --local --no-roughness --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  doc = nlohmann::json::parse(r.out);
  EXPECT_TRUE(doc["organized"].is_null()) << doc["organized"];
  r = Exec("analyze " + jittered + " --local --no-roughness --resample 5um --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["resample"]["method"], "scattered");
}

struct BadCase {
  std::string name;
  std::string file_content;  // empty name = no file written
  std::string file_name;
  std::string flags;
  int exit_code;
  std::string message;
};

TEST_F(GraspClientTest, BadInputGivesExitCodeAndNamedReason) {
  const fs::path wall = RoughWallFile();
  const std::vector<BadCase> cases = {
      {"missing file", "", "", "", 3, "does-not-exist.xyz"},
      {"empty file", "", "empty.xyz", "", 3, "empty.xyz"},
      {"NaN point", "0 0 0\n1 0 0\nnan 1 0\n0 1 0\n", "nan.xyz", "", 3, "point 2"},
      {"garbage line", "0 0 0\n1 0 0\nhello world\n", "garbage.xyz", "", 3, "garbage.xyz:3"},
      {"truncated pcd",
       "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 10\nHEIGHT 1\n"
       "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 10\nDATA binary\n\x01\x02\x03",
       "cut.pcd", "", 3, "cut.pcd"},
      {"wrong field count",
       "VERSION 0.7\nFIELDS x y z\nSIZE 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 1\nHEIGHT 1\n"
       "POINTS 1\nDATA ascii\n1 2 3\n",
       "fields.pcd", "", 3, "SIZE"},
      {"two points", "0 0 0\n1e-6 0 0\n", "two.xyz", "", 3, "at least 3"},
      {"unknown units", "", "WALL", "--units furlong", 2, "unknown length unit"},
      {"negative radius", "", "WALL", "--hook-radius -1um", 2, "--hook-radius"},
      {"bad radius unit", "", "WALL", "--hook-radius 10parsec", 2, "unknown unit"},
      {"theta out of range", "", "WALL", "--theta-min 90", 2, "--theta-min"},
      {"zero direction", "", "WALL", "--direction 0,0,0", 2, "--direction"},
      {"short direction", "", "WALL", "--direction 0,1", 2, "x,y,z"},
      {"zero spacing", "", "WALL", "--resample 0", 2, "--resample"},
      {"too many points", "", "WALL", "--max-points 100", 4, "limit"},
      {"unknown flag", "", "WALL", "--hook-radios 10um", 2, "--hook-radios"},
      {"unknown extension", "1 2 3\n", "scan.obj", "", 3, ".obj"},
  };
  for (const BadCase& c : cases) {
    std::string path;
    if (c.file_name == "WALL") {
      path = wall.string() + " --units um";
      if (c.flags.find("--units") != std::string::npos) path = wall.string();
    } else if (c.file_name.empty()) {
      path = dir_.File("does-not-exist.xyz");
    } else {
      path = dir_.Write(c.file_name, c.file_content);
    }
    const CommandRun r = Exec("analyze " + path + " --local " + c.flags);
    EXPECT_EQ(r.exit_code, c.exit_code) << c.name << ": " << r.err;
    EXPECT_THAT(r.err, HasSubstr(c.message)) << c.name;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << c.name << ": one line";
  }
}

// An upward-facing ledge seen in profile: dragging down, the hook catches
// on the ledge's upper face; dragging up there is nothing to catch.
TEST_F(GraspClientTest, ProfileRunsThe2DMethodOnAScan) {
  LedgeWallOptions o;
  o.nx = 9;
  o.ny = 40;
  o.step_height_m = 40e-6;
  const PointPatch wall = MakeLedgeWall(o);
  ASSERT_FALSE(wall.empty()) << wall.source;
  std::ostringstream text;
  text.precision(17);
  for (const auto& p : wall.points) text << p.x() << " " << p.y() << " " << p.z() << "\n";
  const fs::path file = dir_.Write("ledge.xyz", text.str());
  const double x_mid = wall.points[4].x();
  const std::string line = " --through " + std::to_string(x_mid) + ",0 --band 1um --datum 2um";
  const CommandRun down = Exec("profile " + file.string() + " --local --json -" + line);
  ASSERT_EQ(down.exit_code, 0) << down.err;
  const auto doc = nlohmann::json::parse(down.out);
  EXPECT_GT(doc["summary"]["graspable_points"].get<int>(), 0);
  EXPECT_FALSE(doc["curve_types"].empty());
  const CommandRun up = Exec("profile " + file.string() + " --local --drag-up --json -" + line);
  ASSERT_EQ(up.exit_code, 0) << up.err;
  EXPECT_EQ(nlohmann::json::parse(up.out)["summary"]["graspable_points"].get<int>(), 0);
  const CommandRun bad = Exec("profile " + file.string() + " --local --band -1um");
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_THAT(bad.err, HasSubstr("half_width"));
}

TEST_F(GraspClientTest, UsageErrors) {
  EXPECT_EQ(Exec("").exit_code, 2);
  EXPECT_EQ(Exec("frobnicate").exit_code, 2);
  const CommandRun no_local = Exec("analyze " + RoughWallFile().string());
  EXPECT_EQ(no_local.exit_code, 2);
  EXPECT_THAT(no_local.err, HasSubstr("--local"));
  const CommandRun help = Exec("analyze --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* flag : {"--hook-radius", "--theta-min", "--direction", "--claw-directions",
                           "--resample", "--units", "--json", "--dump-points", "--wall-frame"}) {
    EXPECT_THAT(help.out, HasSubstr(flag));
  }
}

}  // namespace
}  // namespace clawplan

// --- grasp_client plan: recommended claw poses ---

namespace clawplan {
namespace {

// The claw of tests/core/claw/claw_test_walls.h (SmallClaw) as a claw file: arms
// at 80 µm, 3 hooks 24 µm apart, stroke 40 µm, tip radius 10 µm.
constexpr char kSmallClawJson[] = R"({
  "hook_tip_radius_m": 1e-5,
  "stroke_m": 4e-5,
  "arms": {
    "upper": {"offset_m": [0, 8e-5], "hook_count": 3, "hook_spacing_m": 2.4e-5},
    "lower": {"offset_m": [0, -8e-5], "hook_count": 3, "hook_spacing_m": 2.4e-5},
    "left": {"offset_m": [-8e-5, 0], "hook_count": 3, "hook_spacing_m": 2.4e-5},
    "right": {"offset_m": [8e-5, 0], "hook_count": 3, "hook_spacing_m": 2.4e-5}
  }
})";

// TwoBandWall of tests/core/claw/claw_test_walls.h (copied: an n x n grid at
// 4 µm centred on 0 with two raised ridges of height h; the upper ridge's
// upward-facing face at y = up, the lower ridge's downward-facing face at
// y = down), written as XYZ in micrometres.
std::string TwoBandWallXyz(int n, double up, double down, double width = 24e-6, double h = 28e-6) {
  constexpr double s = 4e-6;
  auto near = [](double a, double b) { return (a > b ? a - b : b - a) < 1e-3 * s; };
  std::ostringstream out;
  out.precision(17);
  auto put = [&](double x, double y, double z) {
    out << x * 1e6 << " " << y * 1e6 << " " << z * 1e6 << "\n";
  };
  for (int j = 0; j < n; ++j) {
    const double y = (j - (n - 1) / 2.0) * s;
    const bool face = near(y, up) || near(y, up - width) || near(y, down) || near(y, down + width);
    const bool raised = (y < up && y > up - width) || (y > down && y < down + width);
    for (int i = 0; i < n; ++i) {
      const double x = (i - (n - 1) / 2.0) * s;
      if (face) {
        for (double z = 0; z <= h + 1e-3 * s; z += s) put(x, y, z);
      } else {
        put(x, y, raised ? h : 0.0);
      }
    }
  }
  return out.str();
}

// A flat 72 x 72 wall at 4 µm (284 µm: room for the 200 µm claw with its
// stroke, and no graspable ground), as XYZ in micrometres.
std::string FlatWallXyz() {
  PlaneWallOptions o;
  o.nx = o.ny = 72;
  const PointPatch flat = MakePlaneWall(o);
  std::ostringstream s;
  s.precision(17);
  for (const auto& p : flat.points)
    s << p.x() * 1e6 << " " << p.y() * 1e6 << " " << p.z() * 1e6 << "\n";
  return s.str();
}

constexpr char kPlanFlags[] =
    " --local --units um --threads 2 --step 4um --min-separation 20um --top 3";

TEST_F(GraspClientTest, PlanOnTwoBandWallFindsPosesCatchingOnBothBands) {
  const std::string wall = dir_.Write("bands.xyz", TwoBandWallXyz(72, 58e-6, -58e-6));
  const std::string claw = dir_.Write("claw.json", kSmallClawJson);
  const std::string json = dir_.File("plan.json"), svg = dir_.File("plan.svg");
  const CommandRun r =
      Exec("plan " + wall + kPlanFlags + " --claw " + claw + " --json " + json + " --svg " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("#1 centre ("));
  EXPECT_THAT(r.out, HasSubstr("upper  3/3 hooks caught"));
  EXPECT_THAT(r.out, HasSubstr("lower  3/3 hooks caught"));
  EXPECT_THAT(r.out, HasSubstr("13.9 m/s^2"));
  EXPECT_THAT(r.out, ::testing::Not(HasSubstr("no feasible pose")));

  const nlohmann::json doc = nlohmann::json::parse(ReadFile(json));
  EXPECT_EQ(doc["reason"], "");
  EXPECT_EQ(doc["claw"]["stroke_m"], 4e-5);
  ASSERT_GE(doc["poses"].size(), 1u);
  for (const auto& pose : doc["poses"]) {
    EXPECT_TRUE(pose["feasible"].get<bool>());
    ASSERT_EQ(pose["claws"].size(), 4u);
    EXPECT_EQ(pose["claws"][0]["name"], "upper");
    EXPECT_EQ(pose["claws"][1]["name"], "lower");
    for (int k = 0; k < 2; ++k) {
      EXPECT_EQ(pose["claws"][k]["caught_hooks"], 3);
      ASSERT_EQ(pose["claws"][k]["hooks"].size(), 3u);
      for (const auto& hook : pose["claws"][k]["hooks"]) {
        EXPECT_TRUE(hook["caught"].get<bool>());
        EXPECT_LE(hook["travel_m"].get<double>(), 4e-5);
        EXPECT_EQ(hook["contact_centre_m"].size(), 3u);
      }
    }
    EXPECT_DOUBLE_EQ(pose["holding_force_n"].get<double>(), 12.7);
    EXPECT_GT(pose["max_wall_acceleration_mps2"].get<double>(), 0);
  }
  EXPECT_GT(doc["summary"]["feasible_poses"].get<int>(), 0);

  // The map with the poses drawn: one group per reported pose, best on top;
  // a single-cloud plan's hooks are exact (scan): catches with their dots,
  // nothing estimated.
  const std::string picture = ReadFile(svg);
  ASSERT_EQ(picture.rfind("<svg", 0), 0u);
  EXPECT_THAT(picture, HasSubstr("<g id=\"poses\""));
  EXPECT_THAT(picture, HasSubstr("<g id=\"pose-1\" class=\"pose\">"));
  EXPECT_THAT(picture, HasSubstr("class=\"claw-cross\""));
  EXPECT_THAT(picture, HasSubstr("class=\"hook-catch\""));
  EXPECT_THAT(picture, HasSubstr("class=\"catch-dot\""));
  EXPECT_THAT(picture, ::testing::Not(HasSubstr("class=\"hook-estimated\"")));
  EXPECT_THAT(picture, HasSubstr("<g id=\"pose-label-1\" class=\"pose-label\">"));
  EXPECT_THAT(picture, HasSubstr("claw poses: " + std::to_string(doc["poses"].size()) + " drawn"));
  EXPECT_LT(picture.find("id=\"pose-" + std::to_string(doc["poses"].size()) + "\""),
            picture.find("id=\"pose-1\""));
}

TEST_F(GraspClientTest, PlanOnFlatWallSaysWhyThereIsNoPose) {
  const std::string wall = dir_.Write("flat.xyz", FlatWallXyz());
  const std::string claw = dir_.Write("claw.json", kSmallClawJson);
  const std::string json = dir_.File("flat.json"), svg = dir_.File("flat.svg");
  const CommandRun r =
      Exec("plan " + wall + kPlanFlags + " --claw " + claw + " --json " + json + " --svg " + svg);
  ASSERT_EQ(r.exit_code, 0) << r.err;  // an answer, not an error
  EXPECT_THAT(r.out, HasSubstr("no feasible pose: no graspable ground"));
  const nlohmann::json doc = nlohmann::json::parse(ReadFile(json));
  EXPECT_TRUE(doc["poses"].empty());
  EXPECT_THAT(doc["reason"].get<std::string>(), HasSubstr("no graspable ground"));
  const std::string picture = ReadFile(svg);
  EXPECT_EQ(picture.rfind("<svg", 0), 0u);
  EXPECT_THAT(picture, ::testing::Not(HasSubstr("id=\"poses\"")));
}

// What the API offers, the CLI offers: infeasible poses on request (after
// the feasible ones: none here), and no minimum separation with 0.
TEST_F(GraspClientTest, PlanReturnsInfeasiblePosesAndTakesMinSeparationZero) {
  const std::string wall = dir_.Write("flat.xyz", FlatWallXyz());
  const std::string claw = dir_.Write("claw.json", kSmallClawJson);
  const std::string json = dir_.File("infeasible.json");
  const std::string flags = " --local --units um --threads 2 --step 4um --claw " + claw;
  const CommandRun r = Exec("plan " + wall + flags +
                            " --return-infeasible --min-separation 0 --top 4 --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(ReadFile(json));
  ASSERT_EQ(doc["poses"].size(), 4u);
  for (const auto& pose : doc["poses"]) EXPECT_FALSE(pose["feasible"].get<bool>());
  // Separation 0: neighbouring grid centres may both be reported.
  double closest = 1e9;
  for (std::size_t i = 0; i < doc["poses"].size(); ++i) {
    for (std::size_t j = i + 1; j < doc["poses"].size(); ++j) {
      const double dx = doc["poses"][i]["x_m"].get<double>() - doc["poses"][j]["x_m"].get<double>();
      const double dy = doc["poses"][i]["y_m"].get<double>() - doc["poses"][j]["y_m"].get<double>();
      closest = std::min(closest, std::hypot(dx, dy));
    }
  }
  EXPECT_LT(closest, 4e-5);  // closer than the default separation (the stroke)
  EXPECT_EQ(Exec("plan " + wall + flags + " --min-separation -1").exit_code, 2);
}

// The footprint flags: plan's --footprint / --coverage-cell, analyze's
// --occupancy-cell; bad values are usage errors naming the flag.
TEST_F(GraspClientTest, FootprintFlagsAreCheckedAndReported) {
  const std::string wall = dir_.Write("flat.xyz", FlatWallXyz());
  const std::string claw = dir_.Write("claw.json", kSmallClawJson);
  const std::string json = dir_.File("footprint.json");
  const std::string flags = " --local --units um --threads 2 --step 4um --claw " + claw;
  CommandRun r = Exec("plan " + wall + flags + " --footprint bbox --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(ReadFile(json))["summary"]["footprint"], "bounding_box");
  r = Exec("plan " + wall + flags + " --coverage-cell 8um --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(ReadFile(json));
  EXPECT_EQ(doc["summary"]["footprint"], "occupancy");
  EXPECT_NEAR(doc["summary"]["occupancy_cell_m"].get<double>(), 8e-6, 1e-12);
  r = Exec("plan " + wall + flags + " --footprint holes");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--footprint: expected occupancy or bbox"), std::string::npos) << r.err;
  r = Exec("plan " + wall + flags + " --coverage-cell 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--coverage-cell must be > 0"), std::string::npos) << r.err;
  r = Exec("plan " + wall + flags + " --occupancy-cell 8um");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--occupancy-cell is not a plan flag"), std::string::npos) << r.err;
  r = Exec("analyze " + wall + " --local --units um --occupancy-cell 0");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--occupancy-cell must be > 0"), std::string::npos) << r.err;
  EXPECT_EQ(Exec("analyze " + wall + " --local --units um --occupancy-cell 8um").exit_code, 0);
}

TEST_F(GraspClientTest, PlanRejectsABadClawFileNamingFileAndKey) {
  const std::string wall = dir_.Write("bands.xyz", TwoBandWallXyz(20, 14e-6, -14e-6));
  const std::string typo = dir_.Write("typo.json", R"({"strok_m": 4e-5})");
  const CommandRun r = Exec("plan " + wall + kPlanFlags + " --claw " + typo);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("typo.json"));
  EXPECT_THAT(r.err, HasSubstr("strok_m"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;

  const std::string bad = dir_.Write("bad.json", R"({"arms": {"lower": {"hook_count": 0}}})");
  const CommandRun b = Exec("plan " + wall + kPlanFlags + " --claw " + bad);
  EXPECT_EQ(b.exit_code, 3) << b.err;
  EXPECT_THAT(b.err, HasSubstr("arms.lower.hook_count"));

  const CommandRun missing = Exec("plan " + wall + kPlanFlags + " --claw " + dir_.File("no.json"));
  EXPECT_NE(missing.exit_code, 0);
  EXPECT_THAT(missing.err, HasSubstr("no.json"));
}

TEST_F(GraspClientTest, PlanPrintClawParsesBack) {
  const CommandRun r = Exec("plan --print-claw");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["stroke_m"], 17.5e-3);
  EXPECT_EQ(doc["driving_force_n"], 12.7);
  EXPECT_EQ(doc["arms"]["upper"]["hook_count"], 8);
  // What it prints is a valid claw file, and --claw FILE --print-claw
  // prints the same again.
  const std::string file = dir_.Write("default.json", r.out);
  const CommandRun again = Exec("plan --claw " + file + " --print-claw");
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_EQ(again.out, r.out);

  const CommandRun small =
      Exec("plan --claw " + dir_.Write("small.json", kSmallClawJson) + " --print-claw");
  ASSERT_EQ(small.exit_code, 0) << small.err;
  EXPECT_EQ(nlohmann::json::parse(small.out)["arms"]["left"]["hook_count"], 3);
}

// --- plan --fine-patch: multi-scale plans ---

using test_support::XyzMicrometres;

using test_support::kSmallClaw60Json;

constexpr char kMultiScaleFlags[] =
    " --local --units um --threads 2 --top 12 --min-separation 0 --return-infeasible";

// tests/core/claw/multiscale_planner_test.cc's scene: a flat 1 mm claw-scale
// grid at 24 µm and a 97 x 97 texture patch at 4 µm in its middle.
TEST_F(GraspClientTest, PlanWithAFinePatchReportsItAndTheHooksSources) {
  const std::string wall =
      dir_.Write("coarse.xyz", XyzMicrometres(claw_test_walls::FlatClawScale(43, 24e-6)));
  const std::string fine =
      dir_.Write("texture.xyz", XyzMicrometres(claw_test_walls::FineTexture(22)));
  const std::string claw = dir_.Write("claw.json", kSmallClaw60Json);
  const std::string json = dir_.File("plan.json");
  const CommandRun r = Exec("plan " + wall + kMultiScaleFlags + " --claw " + claw +
                            " --fine-patch " + fine + " --json " + json);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("\n1 fine patch (9409 points, "));
  EXPECT_THAT(r.out, HasSubstr("hooks inside them are exact, the others estimated by the catch "
                               "model (smallest effective sample size "));
  EXPECT_THAT(r.out, HasSubstr("#1 centre ("));

  const nlohmann::json doc = nlohmann::json::parse(ReadFile(json));
  EXPECT_EQ(doc["fine_patches"], (nlohmann::json::array({{{"name", fine}, {"points", 9409}}})))
      << doc["fine_patches"];
  EXPECT_EQ(doc["summary"]["fine_patch_points"], 9409);
  EXPECT_GT(doc["summary"]["fine_patch_contacts"].get<int>(), 0);
  EXPECT_GT(doc["summary"]["catch_model_min_effective_sample_size"].get<double>(), 0);
  ASSERT_FALSE(doc["poses"].empty());
  std::map<std::string, int> sources;
  for (const auto& pose : doc["poses"]) {
    EXPECT_GE(pose["feasible_probability"].get<double>(), 0);
    EXPECT_LE(pose["feasible_probability"].get<double>(), 1);
    for (const auto& c : pose["claws"]) {
      for (const auto& hook : c["hooks"]) {
        ASSERT_TRUE(hook.contains("source")) << hook;
        const std::string source = hook["source"];
        ++sources[source];
        if (source == "fine_patch") {
          EXPECT_EQ(hook["fine_patch"], 0) << hook;
        }
        if (source == "model") {
          EXPECT_LE(hook["catch_probability_low"].get<double>(),
                    hook["catch_probability"].get<double>());
          EXPECT_GE(hook["catch_probability_high"].get<double>(),
                    hook["catch_probability"].get<double>());
        }
      }
    }
  }
  EXPECT_GT(sources["fine_patch"], 0);
  EXPECT_GT(sources["model"], 0);
  EXPECT_EQ(sources.size(), 2u) << "a flat claw-scale scan at 24 µm resolves no catch of its own";
}

TEST_F(GraspClientTest, PlanNamesAMissingOrBadFinePatchFile) {
  const std::string wall = dir_.Write("bands.xyz", TwoBandWallXyz(20, 14e-6, -14e-6));
  const std::string missing = dir_.File("no-such-patch.xyz");
  CommandRun r = Exec("plan " + wall + kPlanFlags + " --fine-patch " + missing);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("no-such-patch.xyz"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  const std::string nan = dir_.Write("nan-patch.xyz", "0 0 0\n1 0 0\nnan 1 0\n0 1 0\n");
  r = Exec("plan " + wall + kPlanFlags + " --fine-patch " + nan);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("nan-patch.xyz"));
  // A readable patch that does not lie on the scan is bad input too, named
  // by its place and file.
  PointPatch far = claw_test_walls::FineTexture(23, 10);
  for (Eigen::Vector3d& p : far.points) p.x() += 1e-3;
  const std::string far_file = dir_.Write("far.xyz", XyzMicrometres(far));
  r = Exec("plan " + wall + kPlanFlags + " --fine-patch " + far_file);
  EXPECT_EQ(r.exit_code, 3) << r.err;
  EXPECT_THAT(r.err, HasSubstr("fine_patches[0] ('" + far_file + "'): points: x-y box"));
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
}

// synth --fine-patch-of MACRO: a fine patch of a claw-scale synth grid, an
// organized grid around --centre (absolute) of side --size.
TEST_F(GraspClientTest, SynthWritesAFinePatchOfAMacroGrid) {
  const std::string macro = dir_.File("macro.xyz");
  CommandRun r =
      Exec("synth " + macro + " --nx 20 --ny 20 --spacing 50um --rms 10um --correlation 200um");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string fine = dir_.File("fine.xyz");
  r = Exec("synth " + fine + " --fine-patch-of " + macro + " --centre 0.1mm,-0.2mm --size 0.2mm");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_THAT(r.out, HasSubstr("wrote " + fine + ": fine patch of " + macro + ", 51 x 51 points"));
  r = Exec("analyze " + fine + " --local --no-roughness --json -");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["organized"], (nlohmann::json{{"width", 51}, {"height", 51}})) << doc["organized"];
  Result<PointPatch> patch = ReadScan(fine);
  ASSERT_TRUE(patch.ok()) << patch.status().ToString();
  const BoundingBox box = ComputeBoundingBox(patch->points);
  EXPECT_NEAR(patch->origin.x() + box.min.x(), 0.0, 1e-9);
  EXPECT_NEAR(patch->origin.x() + box.max.x(), 0.2e-3, 1e-9);
  EXPECT_NEAR(patch->origin.y() + box.min.y(), -0.3e-3, 1e-9);
  EXPECT_NEAR(patch->origin.y() + box.max.y(), -0.1e-3, 1e-9);

  struct Refused {
    std::string flags;
    int exit_code;
    std::string message;
  };
  const std::string of = " --fine-patch-of " + macro;
  const std::vector<Refused> cases = {
      {of + " --centre 0,0 --nx 10", 2, "--nx does not go with --fine-patch-of"},
      {of + " --centre 0,0 --jitter 1um", 2, "--jitter does not go with --fine-patch-of"},
      {of + " --size 0.2mm", 2, "--fine-patch-of needs --centre X,Y"},
      {of + " --centre 0.1mm", 2, "--centre: expected X,Y (got '0.1mm')"},
      {of + " --centre 5mm,0 --size 0.2mm", 2, "--centre 5mm,0 with --size 0.2mm: the square"},
      {of + " --centre 0,0 --size 2mm", 2, "--centre 0,0 with --size 2mm: the square"},
      {of + " --centre 0,0 --size 0", 2, "--size must be > 0 (got '0')"},
      {of + " --centre 0,0 --size 2um", 2, "--size 2um: the square needs at least 2 x 2 nodes"},
      {" --centre 0,0", 2, "--centre and --size go with --fine-patch-of"},
      {" --fine-patch-of " + dir_.File("no-macro.xyz") + " --centre 0,0", 3, "no-macro.xyz"},
  };
  for (const Refused& c : cases) {
    const CommandRun bad = Exec("synth " + dir_.File("bad.xyz") + c.flags);
    EXPECT_EQ(bad.exit_code, c.exit_code) << c.flags << ": " << bad.err;
    EXPECT_THAT(bad.err, HasSubstr(c.message)) << c.flags;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << c.flags << ": " << bad.err;
  }
  EXPECT_FALSE(fs::exists(dir_.File("bad.xyz")));
}

TEST_F(GraspClientTest, PlanUsage) {
  const CommandRun help = Exec("plan --help");
  EXPECT_EQ(help.exit_code, 0);
  for (const char* flag : {"--claw", "--yaw-range", "--yaw-step", "--step", "--top",
                           "--min-separation", "--json", "--svg", "--print-claw", "--wall-frame"}) {
    EXPECT_THAT(help.out, HasSubstr(flag));
  }
  const std::string wall = dir_.Write("bands.xyz", TwoBandWallXyz(20, 14e-6, -14e-6));
  EXPECT_EQ(Exec("plan " + wall).exit_code, 2);
  const CommandRun dir = Exec("plan " + wall + " --local --claw-directions");
  EXPECT_EQ(dir.exit_code, 2);
  EXPECT_THAT(dir.err, HasSubstr("--claw-directions"));
  EXPECT_EQ(Exec("plan " + wall + " --local --top 0").exit_code, 2);
  EXPECT_EQ(Exec("plan " + wall + " --local --yaw-range 200").exit_code, 2);
}

}  // namespace
}  // namespace clawplan
