// catch_calibration: scores the multi-scale planner's catch model against
// exact ground truth on generated two-scale walls (catch_calibration.h) and
// prints the reliability table.
//
//   catch_calibration [--walls N] [--seed S] [--check] [--verbose]
//
// With --check the exit status is 1 unless every decile with at least 30
// hooks lies within 0.05 of its prediction, the Brier score beats
// predicting the mean catch rate by at least 20 % and every exact
// fine-patch hook equals the truth.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include "catch_calibration.h"

int main(int argc, char** argv) {
  clawplan::calibration::CalibrationOptions o;
  bool check = false;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> const char* {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "catch_calibration: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--walls") {
      o.walls = std::atoi(value());
    } else if (a == "--seed") {
      o.first_seed = std::strtoull(value(), nullptr, 10);
    } else if (a == "--patches") {
      o.patches = std::atoi(value());
    } else if (a == "--stroke-um") {
      o.stroke_m = std::atof(value()) * 1e-6;
    } else if (a == "--check") {
      check = true;
    } else if (a == "--verbose") {
      o.verbose = true;
    } else {
      std::fprintf(stderr,
                   "usage: catch_calibration [--walls N] [--seed S] [--patches K] "
                   "[--stroke-um U] [--check] [--verbose]\n");
      return 2;
    }
  }
  if (o.walls < 1 || o.patches < 1) {
    std::fprintf(stderr, "catch_calibration: --walls and --patches must be >= 1\n");
    return 2;
  }
  clawplan::Result<clawplan::calibration::CalibrationReport> r =
      clawplan::calibration::RunCatchCalibration(o);
  if (!r.ok()) {
    std::fprintf(stderr, "catch_calibration: %s\n", r.status().ToString().c_str());
    return 3;
  }
  std::fputs(r->Table().c_str(), stdout);
  if (check) {
    std::string why;
    if (!r->MeetsTargets(30, 0.05, 0.20, &why)) {
      std::fprintf(stderr, "catch_calibration: targets missed: %s\n", why.c_str());
      return 1;
    }
    std::puts("targets met: every decile with >= 30 hooks within 0.05, Brier skill >= 20 %");
  }
  return 0;
}
