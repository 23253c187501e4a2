#include "prometheus_text.h"

#include <cstdlib>
#include <sstream>

namespace clawplan::test_support {
namespace {

bool NameChar(char c, bool first) {
  const bool alpha = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_' || c == ':';
  return alpha || (!first && c >= '0' && c <= '9');
}

// Reads `name{labels} value` into *out; false on anything else.
bool ParseSample(const std::string& line, Sample* out) {
  std::size_t i = 0;
  while (i < line.size() && NameChar(line[i], i == 0)) ++i;
  if (i == 0) return false;
  out->name = line.substr(0, i);
  if (i < line.size() && line[i] == '{') {
    ++i;
    while (i < line.size() && line[i] != '}') {
      const std::size_t key_start = i;
      while (i < line.size() && NameChar(line[i], i == key_start)) ++i;
      const std::string key = line.substr(key_start, i - key_start);
      if (key.empty() || line.compare(i, 2, "=\"") != 0) return false;
      i += 2;
      std::string value;
      for (; i < line.size() && line[i] != '"'; ++i) {
        if (line[i] != '\\') {
          value.push_back(line[i]);
          continue;
        }
        if (++i >= line.size()) return false;
        value.push_back(line[i] == 'n' ? '\n' : line[i]);  // \\ \" \n
      }
      if (i >= line.size()) return false;
      ++i;  // the closing quote
      out->labels[key] = value;
      if (i < line.size() && line[i] == ',') ++i;
    }
    if (i >= line.size()) return false;
    ++i;  // '}'
  }
  if (i >= line.size() || line[i] != ' ') return false;
  const std::string value = line.substr(i + 1);
  if (value == "+Inf" || value == "-Inf" || value == "NaN") {
    out->value = std::strtod(value == "NaN" ? "nan" : value.c_str(), nullptr);
    return true;
  }
  char* end = nullptr;
  out->value = std::strtod(value.c_str(), &end);
  // A timestamp may follow the value; prometheus-cpp writes none.
  return end != value.c_str() && (*end == '\0' || *end == ' ');
}

}  // namespace

PrometheusSamples::PrometheusSamples(const std::string& text) {
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    if (line[0] == '#') {
      std::istringstream words(line.substr(1));
      std::string keyword, name, type;
      words >> keyword >> name >> type;
      if (keyword == "TYPE") types_[name] = type;
      continue;
    }
    Sample sample;
    if (!ParseSample(line, &sample)) {
      if (error_.empty()) error_ = "not a sample line: '" + line + "'";
      continue;
    }
    samples_.push_back(std::move(sample));
  }
}

std::optional<double> PrometheusSamples::Value(const std::string& name,
                                               const Labels& labels) const {
  for (const Sample& s : samples_) {
    if (s.name == name && s.labels == labels) return s.value;
  }
  return std::nullopt;
}

double PrometheusSamples::Sum(const std::string& name) const {
  double sum = 0;
  for (const Sample& s : samples_) {
    if (s.name == name) sum += s.value;
  }
  return sum;
}

std::string PrometheusSamples::Type(const std::string& name) const {
  const auto it = types_.find(name);
  return it == types_.end() ? "" : it->second;
}

}  // namespace clawplan::test_support
