// PrometheusSamples: the samples of a Prometheus text exposition (format
// 0.0.4) as the metrics tests read them: every `name{label="v",...} value`
// line, looked up by name and by labels in any order, plus the families'
// "# TYPE" lines. Strict enough to fail on a line it cannot read; the
// Python test (metrics_python_test.py) checks the format with Prometheus's
// own parser.
#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

namespace clawplan::test_support {

using Labels = std::map<std::string, std::string>;

struct Sample {
  std::string name;
  Labels labels;
  double value = 0;
};

class PrometheusSamples {
 public:
  // Parses `text`. A line that is neither a comment nor a sample makes
  // ok() false and error() quote it.
  explicit PrometheusSamples(const std::string& text);

  bool ok() const { return error_.empty(); }
  const std::string& error() const { return error_; }
  const std::vector<Sample>& samples() const { return samples_; }

  // The sample `name` with exactly `labels`; nullopt when there is none.
  std::optional<double> Value(const std::string& name, const Labels& labels = {}) const;
  // The sum over every sample named `name`, whatever its labels.
  double Sum(const std::string& name) const;
  // The "# TYPE" of family `name` ("counter", "gauge", "histogram"); ""
  // when not declared.
  std::string Type(const std::string& name) const;

 private:
  std::vector<Sample> samples_;
  std::map<std::string, std::string> types_;
  std::string error_;
};

}  // namespace clawplan::test_support
