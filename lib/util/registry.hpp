#pragma once
// A name -> factory registry for plugins (allocators, planners). Registration is explicit
// (register_builtin_* functions called by the program), so static linking drops nothing.
#include <yaml-cpp/yaml.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "util/input_error.hpp"
#include "util/param_reader.hpp"

namespace m2m {

template <class Plugin>
class Registry {
 public:
  struct Entry {
    std::string name;
    std::string description;  // one line
    // Parses the plugin's parameters from the reader and builds it.
    std::function<std::unique_ptr<Plugin>(ParamReader& reader)> make;
  };

  explicit Registry(std::string kind) : kind_(std::move(kind)) {}

  void add(Entry entry) { entries_.push_back(std::move(entry)); }
  const std::vector<Entry>& entries() const { return entries_; }
  const Entry* find(const std::string& name) const {
    for (const auto& e : entries_)
      if (e.name == name) return &e;
    return nullptr;
  }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : entries_) out.push_back(e.name);
    return out;
  }
  // Builds `name` from its YAML parameters (a null node gives the defaults). Unknown names and
  // bad parameters are InputErrors naming the file and key path.
  std::unique_ptr<Plugin> make(const std::string& name, const YAML::Node& params,
                               const std::string& file, const std::string& key_path) const {
    const Entry* e = find(name);
    if (!e) {
      const std::string near = nearest_word(name, names());
      throw_input_error(file, yaml_line(params),
                        "unknown " + kind_ + " '" + name + "'" +
                            (near.empty() ? "" : " (did you mean '" + near + "'?)"));
    }
    ParamReader reader(params, file, key_path);
    auto plugin = e->make(reader);
    reader.finish();
    return plugin;
  }

 private:
  std::string kind_;
  std::vector<Entry> entries_;
};

}  // namespace m2m
