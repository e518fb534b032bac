#pragma once
// Reads one YAML mapping into typed fields, with range checks, and rejects unknown keys with a
// suggestion of the nearest valid one. Every error is an InputError naming the file, the line and
// the key path ("methods.m2m.beta"). The values read (defaults included) are echoed as JSON so
// that results record every parameter of a run.
#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "util/budget.hpp"

namespace m2m {

class ParamReader {
 public:
  // `node` may be null/undefined (all defaults). `path` is the key path of `node` ("" for root).
  ParamReader(const YAML::Node& node, std::string file, std::string path);

  void read(const std::string& key, int& value, std::int64_t lo, std::int64_t hi);
  void read(const std::string& key, std::int64_t& value, std::int64_t lo, std::int64_t hi);
  void read(const std::string& key, double& value, double lo, double hi);
  void read(const std::string& key, bool& value);
  void read(const std::string& key, std::string& value, const std::vector<std::string>& allowed);
  // {iterations: N, time_limit_s: S}; either may be omitted.
  void read(const std::string& key, Budget& value);
  // Declares `key` known (read by the caller through child()) and records its echo.
  void accept(const std::string& key, nlohmann::json echo_value);
  // An optional key read (and echoed) only when given, so that results files written before
  // it existed keep their parameter echo; absent, `value` keeps its default and the key still
  // appears in the unknown-key message's list. `range`: read()'s bounds, if it takes them.
  template <typename T, typename... Range>
  void read_if_given(const std::string& key, T& value, Range... range) {
    if (has(key))
      read(key, value, range...);
    else
      known_.insert(key);
  }
  // Fails on every key not read. Call once, after the last read.
  void finish();

  bool has(const std::string& key) const;
  YAML::Node child(const std::string& key) const;
  std::string key_path(const std::string& key) const;
  const std::string& file() const { return file_; }
  [[noreturn]] void fail(const std::string& key, const std::string& what) const;
  const nlohmann::json& echo() const { return echo_; }

 private:
  YAML::Node node_;
  std::string file_, path_;
  std::set<std::string> known_;
  nlohmann::json echo_ = nlohmann::json::object();
};

// The candidate nearest to `word` by edit distance, or "" if none is close.
std::string nearest_word(const std::string& word, const std::vector<std::string>& candidates);

// 1-based line of a node, 0 when unknown.
int yaml_line(const YAML::Node& node);

}  // namespace m2m
