#include "config.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>

#include "grid/layouts.hpp"
#include "sim/robot_starts.hpp"
#include "util/input_error.hpp"
#include "util/param_reader.hpp"

namespace m2m {

namespace {

constexpr std::int64_t kMaxTicks = 100'000'000;
constexpr int kMaxAgents = 10'000;

std::string format_number(double d) {
  std::ostringstream out;
  out << d;
  return out.str();
}

template <class T>
T scalar(const std::string& file, const YAML::Node& n, const std::string& path,
         const std::string& what) {
  T v{};
  if (!n.IsScalar() || !YAML::convert<T>::decode(n, v))
    throw_input_error(file, yaml_line(n), "'" + path + "': expected " + what);
  return v;
}

// A scalar or a non-empty list of scalars under `key`; `convert(node, key_path)` checks each.
template <class T, class Convert>
std::vector<T> read_list(ParamReader& r, const std::string& key, Convert convert) {
  const YAML::Node n = r.child(key);
  std::vector<T> out;
  if (n.IsSequence()) {
    if (n.size() == 0) r.fail(key, "expected a non-empty list");
    for (std::size_t i = 0; i < n.size(); ++i)
      out.push_back(convert(n[i], r.key_path(key) + "[" + std::to_string(i) + "]"));
  } else {
    out.push_back(convert(n, r.key_path(key)));
  }
  r.accept(key, out);
  return out;
}

void read_seeds(ParamReader& r, ExperimentConfig& c) {
  const YAML::Node n = r.child("seeds");
  if (n.IsSequence()) {
    c.seeds = read_list<std::uint64_t>(r, "seeds", [&](const YAML::Node& s, const std::string& p) {
      return scalar<std::uint64_t>(c.file, s, p, "a non-negative integer seed");
    });
    return;
  }
  if (r.has("seeds")) {
    const auto count = scalar<std::int64_t>(c.file, n, "seeds", "a seed count or a list of seeds");
    if (count < 1 || count > 100'000) r.fail("seeds", "expected a seed count in [1, 100000]");
    c.seeds.clear();
    for (std::int64_t s = 1; s <= count; ++s) c.seeds.push_back(static_cast<std::uint64_t>(s));
  }
  r.accept("seeds", c.seeds);
}

void read_sweep(ParamReader& root, ExperimentConfig& c, const AllocatorRegistry& allocators) {
  ParamReader r(root.child("sweep"), c.file, "sweep");
  const std::string& file = c.file;
  if (r.has("map"))
    c.maps = read_list<std::string>(r, "map", [&](const YAML::Node& n, const std::string& p) {
      return scalar<std::string>(file, n, p, "a map name or file");
    });
  if (r.has("density"))
    c.densities = read_list<double>(r, "density", [&](const YAML::Node& n, const std::string& p) {
      const double d = scalar<double>(file, n, p, "a density in (0, 1)");
      if (!(d > 0.0 && d < 1.0))
        throw_input_error(file, yaml_line(n),
                          "'" + p + "': expected a density in (0, 1), got " + n.Scalar());
      return d;
    });
  if (r.has("agents"))
    c.agents = read_list<int>(r, "agents", [&](const YAML::Node& n, const std::string& p) {
      const auto a = scalar<std::int64_t>(file, n, p, "a robot count");
      if (a < 1 || a > kMaxAgents)
        throw_input_error(file, yaml_line(n),
                          "'" + p + "': expected a robot count in [1, " +
                              std::to_string(kMaxAgents) + "], got " + n.Scalar());
      return static_cast<int>(a);
    });
  if (r.has("method"))
    c.methods = read_list<std::string>(r, "method", [&](const YAML::Node& n, const std::string& p) {
      const auto name = scalar<std::string>(file, n, p, "a method name");
      if (!allocators.find(method_allocator(name))) {
        const std::string near = nearest_word(method_allocator(name), allocators.names());
        throw_input_error(file, yaml_line(n),
                          "'" + p + "': unknown method '" + name + "'" +
                              (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      return name;
    });
  for (const char* k : {"map", "density", "agents", "method"})
    if (!r.has(k)) r.accept(k, nlohmann::json());
  r.finish();
  root.accept(
      "sweep",
      {{"map", c.maps}, {"density", c.densities}, {"agents", c.agents}, {"method", c.methods}});
}

void read_tasks(ParamReader& root, ExperimentConfig& c) {
  ParamReader r(root.child("tasks"), c.file, "tasks");
  r.read("release_per_tick", c.tasks.release_per_tick, 1, 10'000);
  r.read("max_active", c.tasks.max_active, 1, 1'000'000);
  r.read("skus", c.tasks.skus, 1, 100'000);
  // Scaled to the fleet (issue 12), read only when given so that other configs echo as before.
  if (r.has("release_per_100_robots"))
    r.read("release_per_100_robots", c.release_per_100_robots, 1, 100'000);
  if (r.has("max_active_per_100_robots"))
    r.read("max_active_per_100_robots", c.max_active_per_100_robots, 1, 1'000'000);
  r.finish();
  root.accept("tasks", r.echo());
}

// methods: {name: {params}}: every entry must name a registered method; its parameters are
// checked by building the allocator once.
void read_methods(ParamReader& root, ExperimentConfig& c, const AllocatorRegistry& allocators) {
  const YAML::Node n = root.child("methods");
  nlohmann::json echo = nlohmann::json::object();
  if (n.IsDefined() && !n.IsNull()) {
    if (!n.IsMap()) root.fail("methods", "expected a mapping from method name to parameters");
    for (const auto& kv : n) {
      const std::string name = kv.first.Scalar();
      if (!allocators.find(method_allocator(name))) {
        const std::string near = nearest_word(method_allocator(name), allocators.names());
        throw_input_error(c.file, yaml_line(kv.first),
                          "'methods." + name + "': unknown method" +
                              (near.empty() ? "" : " (did you mean '" + near + "'?)"));
      }
      c.method_params[name] = kv.second;
    }
  }
  for (const auto& m : c.methods) {
    const YAML::Node p = c.method_params.count(m) ? c.method_params[m] : YAML::Node();
    echo[m] = allocators.make(method_allocator(m), p, c.file, "methods." + m)->params();
  }
  for (const auto& [name, p] : c.method_params)
    if (!echo.contains(name))
      echo[name] = allocators.make(method_allocator(name), p, c.file, "methods." + name)->params();
  root.accept("methods", echo);
}

// planner: NAME, or {name: NAME, ...params}.
void read_planner(ParamReader& root, ExperimentConfig& c, const PlannerRegistry& planners) {
  const YAML::Node n = root.child("planner");
  YAML::Node params;
  if (n.IsMap()) {
    if (!n["name"].IsDefined())
      root.fail("planner", "expected a planner name or {name: ..., parameters}");
    c.planner = scalar<std::string>(c.file, n["name"], "planner.name", "a planner name");
    params = YAML::Clone(n);
    params.remove("name");
  } else if (root.has("planner")) {
    c.planner = scalar<std::string>(c.file, n, "planner", "a planner name");
  }
  c.planner_params = params;
  nlohmann::json echo = planners.make(c.planner, params, c.file, "planner")->params();
  echo["name"] = c.planner;
  root.accept("planner", echo);
}

void check_maps(ExperimentConfig& c) {
  const YAML::Node none;
  for (const auto& spec : c.maps) {
    LoadedMap loaded;
    try {
      loaded = load_map_spec(spec);
      validate_warehouse(loaded.grid, spec);
    } catch (const InputError& e) {
      throw InputError(c.file + ": 'sweep.map': " + e.what());
    }
    for (const int a : c.agents)
      if (a > robot_capacity(loaded.grid))
        throw_input_error(c.file, 0,
                          "'sweep.agents': " + std::to_string(a) + " robots do not fit the " +
                              std::to_string(loaded.grid.homes.size()) + " home cells and " +
                              std::to_string(robot_capacity(loaded.grid) -
                                             static_cast<int>(loaded.grid.homes.size())) +
                              " free travel cells of map '" + spec + "'");
  }
}

}  // namespace

std::string method_allocator(const std::string& method) {
  return method.substr(0, method.find('@'));
}

std::string RunSpec::key() const {
  return map + "|" + format_number(density) + "|" + std::to_string(agents) + "|" + method + "|" +
         std::to_string(seed);
}

ExperimentConfig load_config(const std::string& path, const AllocatorRegistry& allocators,
                             const PlannerRegistry& planners) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw_input_error(path, 0, "cannot open the config file");
  if (fs::file_size(path, ec) > (16u << 20))
    throw_input_error(path, 0, "the config file is larger than 16 MiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, "cannot open the config file");
  std::stringstream text;
  text << in.rdbuf();
  return parse_config(text.str(), path, allocators, planners);
}

ExperimentConfig parse_config(const std::string& yaml_text, const std::string& file,
                              const AllocatorRegistry& allocators,
                              const PlannerRegistry& planners) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw_input_error(file, e.mark.line >= 0 ? e.mark.line + 1 : 0, "YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull()) throw_input_error(file, 0, "the config is empty");
  ExperimentConfig c;
  c.file = file;
  c.seeds = {1};
  ParamReader r(root, file, "");
  r.read("name", c.name, {});
  r.read("output", c.output, {});
  r.read("ticks", c.ticks, 1, kMaxTicks);
  r.read("window_ticks", c.window_ticks, 1, 1'000'000);
  r.read("pick_ticks", c.pick_ticks, 0, 10'000);
  r.read("place_ticks", c.place_ticks, 0, 10'000);
  r.read("deadlock_breaking", c.deadlock_breaking);
  // Echoed only when given, so that results files without it stay as they were.
  if (r.has("record")) r.read("record", c.record, {});
  r.read("distance_cache_mb", c.distance_cache_mb, 1, 1 << 20);
  read_seeds(r, c);
  read_sweep(r, c, allocators);
  read_tasks(r, c);
  read_methods(r, c, allocators);
  read_planner(r, c, planners);
  if (r.has("paper")) {
    // Reference numbers to print beside ours: paper: {MAP: {DENSITY: {METHOD: value}}}.
    const YAML::Node p = r.child("paper");
    if (!p.IsMap()) r.fail("paper", "expected {map: {density: {method: throughput}}}");
    for (const auto& m : p) {
      if (!m.second.IsMap()) r.fail("paper", "expected {map: {density: {method: throughput}}}");
      for (const auto& d : m.second) {
        if (!d.second.IsMap()) r.fail("paper", "expected {map: {density: {method: throughput}}}");
        for (const auto& x : d.second)
          c.paper[m.first.Scalar()][d.first.Scalar()][x.first.Scalar()] =
              scalar<double>(file, x.second, "paper", "a throughput number");
      }
    }
  }
  r.accept("paper", c.paper);
  r.finish();
  check_maps(c);
  c.resolved = r.echo();
  return c;
}

std::vector<RunSpec> expand_runs(const ExperimentConfig& config) {
  std::vector<RunSpec> runs;
  for (const auto& map : config.maps)
    for (const double density : config.densities)
      for (const int agents : config.agents)
        for (const auto& method : config.methods)
          for (const auto seed : config.seeds)
            runs.push_back({static_cast<int>(runs.size()), map, density, agents, method, seed});
  return runs;
}

}  // namespace m2m
