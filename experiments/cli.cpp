// The `m2m` command (DESIGN.md §4): run, validate, list, map, tables, merge, check, compare,
// plan, scen, replay, over the methods of the registries it is given (cli.hpp).
// Exit codes: 0 success; 1 a run failed (the others still finish and are written); 2 bad input.
#include "cli.hpp"

#include <unistd.h>

#include <CLI/CLI.hpp>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <thread>

#include "alloc/allocator.hpp"
#include "builtin_registries.hpp"
#include "compare_command.hpp"
#include "config.hpp"
#include "grid/layouts.hpp"
#include "grid/map_summary.hpp"
#include "mapf/planner.hpp"
#include "plan_command.hpp"
#include "regression_check.hpp"
#include "replay_command.hpp"
#include "results.hpp"
#include "runner.hpp"
#include "scen_command.hpp"
#include "tables.hpp"
#include "util/input_error.hpp"

namespace {

using namespace m2m;

int cmd_validate(const Registries& reg, const std::string& path) {
  const ExperimentConfig c = load_config(path, reg);
  const auto runs = expand_runs(c);
  std::printf("%s: %s, %zu runs, %lld ticks each, planner %s\n", path.c_str(),
              c.name.empty() ? "(unnamed)" : c.name.c_str(), runs.size(),
              static_cast<long long>(c.ticks), c.planner.c_str());
  for (const RunSpec& r : runs) {
    if (!r.task_file.empty()) {
      std::printf("%4d  map=%s task_file=%s agents=%d method=%s seed=%llu\n", r.index + 1,
                  r.map.c_str(), r.task_file.c_str(), r.agents, r.method.c_str(),
                  static_cast<unsigned long long>(r.seed));
      continue;
    }
    std::printf("%4d  map=%s density=%g agents=%d method=%s seed=%llu\n", r.index + 1,
                r.map.c_str(), r.density, r.agents, r.method.c_str(),
                static_cast<unsigned long long>(r.seed));
  }
  return 0;
}

int cmd_list(const Registries& reg) {
  std::printf("allocators (sweep.method):\n");
  for (const auto& e : reg.allocators.entries()) {
    std::printf("  %-10s %s\n", e.name.c_str(), e.description.c_str());
    const auto a = reg.allocators.make(e.name, YAML::Node(), "(defaults)", "methods." + e.name);
    std::printf("  %-10s defaults: %s\n", "", a->params().dump().c_str());
  }
  std::printf("methods that assign and plan together (sweep.method; one-to-one task files):\n");
  for (const auto& e : reg.coordinators.entries()) {
    std::printf("  %-10s %s\n", e.name.c_str(), e.description.c_str());
    const auto c = reg.coordinators.make(e.name, YAML::Node(), "(defaults)", "methods." + e.name);
    std::printf("  %-10s defaults: %s\n", "", c->params().dump().c_str());
  }
  std::printf("planners (planner):\n");
  for (const auto& e : reg.planners.entries()) {
    std::printf("  %-10s %s\n", e.name.c_str(), e.description.c_str());
    const auto p = reg.planners.make(e.name, YAML::Node(), "(defaults)", "planner");
    std::printf("  %-10s defaults: %s\n", "", p->params().dump().c_str());
  }
  return 0;
}

int cmd_map(const std::string& spec, const std::string& size, bool grid_only) {
  // The picture and the reachability verdict are shown even for a broken warehouse.
  MapOptions options;
  options.validate = false;
  const LoadedMap loaded = load_map_spec(spec, options, size);
  for (const auto& w : loaded.warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
  std::fputs((grid_only ? grid_text(loaded.grid) : describe_map(loaded.grid)).c_str(), stdout);
  return 0;
}

int cmd_run(const Registries& reg, const std::string& path, RunnerOptions options,
            const std::string& shard) {
  ExperimentConfig c = load_config(path, reg);
  if (!options.record.empty()) c.record = options.record;
  if (!shard.empty()) {
    int k = 0, n = 0;
    char tail = 0;
    if (std::sscanf(shard.c_str(), "%d/%d%c", &k, &n, &tail) != 2 || n < 1 || k < 1 || k > n)
      throw InputError("--shard: expected K/N with 1 <= K <= N, got '" + shard + "'");
    options.shard_k = k;
    options.shard_n = n;
  }
  std::signal(SIGINT, [](int) { on_stop_signal(); });
  std::signal(SIGTERM, [](int) { on_stop_signal(); });
  const SweepOutcome out = run_sweep(c, options, reg);
  const std::string written = options.output.empty() ? c.output : options.output;
  std::fprintf(stderr, "%d runs: %d run now, %d already done, %d failed%s%s\n", out.runs_total,
               out.runs_done, out.runs_skipped, out.runs_failed,
               written.empty() ? "" : "; results in ", written.c_str());
  if (out.runs_done + out.runs_skipped < out.runs_total) {
    std::fprintf(stderr, "stopped early: rerun with --resume to finish\n");
    return 1;
  }
  return out.runs_failed > 0 ? 1 : 0;
}

int cmd_tables(const std::string& path, const std::string& format) {
  nlohmann::json doc = read_results(path);
  doc["tables"] = aggregate_tables(doc["runs"]);  // files written before a table field existed
  std::fputs(format_tables(doc, format).c_str(), stdout);
  return 0;
}

int cmd_compare(const std::vector<std::string>& paths, const std::string& baseline,
                const std::string& metric, const std::string& by_name) {
  const CompareBy by = by_name == "planner" ? CompareBy::kPlanner : CompareBy::kMethod;
  std::vector<nlohmann::json> files;
  for (const auto& p : paths) files.push_back(read_results(p));
  const nlohmann::json pooled = files.size() == 1 ? files.front() : pool_results(files, paths);
  std::string name = paths.front();
  for (std::size_t i = 1; i < paths.size(); ++i) name += ", " + paths[i];
  const auto rows = compare_methods(pooled, baseline, metric, name, by);
  std::fputs(format_comparison(rows, baseline, metric, by).c_str(), stdout);
  return 0;
}

int cmd_merge(const std::vector<std::string>& inputs, const std::string& output) {
  std::vector<nlohmann::json> parts;
  for (const auto& p : inputs) parts.push_back(read_results(p));
  write_json_atomic(output, merge_results(parts, inputs));
  std::fprintf(stderr, "merged %zu files into %s\n", inputs.size(), output.c_str());
  return 0;
}

int cmd_check(const std::string& path, const std::string& baseline, double tolerance,
              bool same_seeds) {
  const CheckReport r =
      same_seeds ? check_same_seeds(read_results(path), read_results(baseline), baseline)
                 : check_against_baseline(read_results(path), read_results(baseline), tolerance);
  std::fputs(r.text.c_str(), stdout);
  return r.passed ? 0 : 1;
}

}  // namespace

int m2m::cli_main(int argc, char** argv, Registries& registries) {
  try {
    registries.check_names();
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
  CLI::App app{"m2m: many-to-many multi-agent pickup and delivery benchmarking harness"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string(M2M_VERSION) + " (" + M2M_GIT + ")");

  std::string config, out, shard, map_spec, size, results_path, baseline, format = "md";
  std::string scen, planner = "pbs";
  std::string compare_baseline, compare_metric = "throughput_per_min";
  std::vector<std::string> inputs;
  RunnerOptions ropt;
  ropt.jobs = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  bool quiet = false, grid_only = false;
  double tolerance = 0.03, seconds = 0.0;
  int k = 0;

  auto* run = app.add_subcommand("run", "run every spec of a config and write the results JSON");
  run->add_option("config", config, "experiment config (YAML)")->required();
  run->add_option("-o,--output", ropt.output, "results file (default: the config's output)");
  run->add_option("-j,--jobs", ropt.jobs, "worker threads (default: all cores)")
      ->check(CLI::Range(1, 256));
  run->add_option("--shard", shard, "run every N-th run starting at K (1-based), e.g. 2/4");
  run->add_flag("--resume", ropt.resume, "skip the runs the results file already holds");
  run->add_flag("--quiet", quiet, "no progress on stderr");
  run->add_option("--record", ropt.record, "write one replay file per run into this directory");

  auto* validate = app.add_subcommand("validate", "parse and check a config; print the run list");
  validate->add_option("config", config, "experiment config (YAML)")->required();

  auto* list = app.add_subcommand("list", "registered allocators and planners");

  auto* map = app.add_subcommand("map", "cell counts, reachability and a picture of a map");
  map->add_option("map", map_spec, "layout name (restricted, open_top, open[-HxW]) or map file")
      ->required();
  map->add_option("--size", size, "layout size HxW, e.g. 61x100");
  map->add_flag("--grid", grid_only, "print the grid rows alone, in the paper's format");

  auto* tables = app.add_subcommand("tables", "the aggregated tables of a results file");
  tables->add_option("results", results_path, "results JSON")->required();
  tables->add_option("--format", format, "md or csv")->check(CLI::IsMember({"md", "csv"}));

  auto* merge = app.add_subcommand("merge", "join result parts (shards) into one file");
  merge->add_option("parts", inputs, "result parts")->required();
  merge->add_option("-o,--output", out, "merged results file")->required();

  auto* check = app.add_subcommand("check", "compare results with a baseline (regression check)");
  check->add_option("results", results_path, "results JSON")->required();
  check->add_option("--baseline", baseline, "baseline results JSON")->required();
  auto* tolerance_opt =
      check->add_option("--tolerance", tolerance, "allowed relative drop of mean throughput")
          ->check(CLI::Range(0.0, 1.0));
  bool same_seeds = false;
  check
      ->add_flag("--same-seeds", same_seeds,
                 "run by run against the baseline's runs of the same seeds, within each cell's "
                 "95% CI")
      ->excludes(tolerance_opt);

  auto* plan =
      app.add_subcommand("plan", "solve a one-shot MAPF instance from a MovingAI .scen file");
  plan->add_option("map", map_spec, "map spec or file")->required();
  plan->add_option("scen", scen, "MovingAI .scen file")->required();
  plan->add_option("-k", k, "use the first N agents of the scenario")->check(CLI::Range(1, 100000));
  plan->add_option("--planner", planner, "registered planner");
  plan->add_option("-t", seconds, "time limit in seconds")->check(CLI::Range(0.0, 1e6));
  plan->add_option("-o", out, "write the paths (mapf-visualizer format)");
  std::string planner_params;
  plan->add_option("-p,--planner-params", planner_params,
                   "planner parameters as YAML, e.g. '{low_level: astar}'");

  auto* scen_cmd = app.add_subcommand(
      "scen", "write random one-shot instances (home cells to endpoints) as MovingAI .scen files");
  int scen_robots = 0, scen_count = 1;
  std::uint64_t scen_seed = 1;
  scen_cmd->add_option("map", map_spec, "map spec or file")->required();
  scen_cmd->add_option("-n", scen_robots, "robots per instance")
      ->required()
      ->check(CLI::Range(1, 100000));
  scen_cmd->add_option("-k", scen_count, "number of instances")->check(CLI::Range(1, 100000));
  scen_cmd->add_option("--seed", scen_seed, "seed of instance 1 (instance i: derived stream i)");
  scen_cmd->add_option("-o", out, "output directory")->required();
  std::string replay_file;
  plan->add_option("--replay", replay_file, "write the plan as a replay (for m2m replay)");

  std::int64_t at = -1;
  auto* replay = app.add_subcommand("replay", "a self-contained HTML page that plays a replay");
  replay->add_option("replay", results_path, "replay file (m2m run --record, m2m plan --replay)")
      ->required();
  replay->add_option("-o,--output", out, "the page to write (open PAGE.html#t=TICK)");
  replay->add_option("--at", at, "print the state at this tick as JSON")
      ->check(CLI::NonNegativeNumber);

  auto* compare = app.add_subcommand(
      "compare", "paired differences of every method against a baseline, with 95% CIs and tests");
  std::vector<std::string> compare_inputs;
  std::string compare_by = "method";
  compare->add_option("results", compare_inputs, "results JSON (several: their runs pooled)")
      ->required();
  compare->add_option("--baseline", compare_baseline, "the method (or planner) to compare against")
      ->required();
  compare->add_option("--by", compare_by, "the compared dimension: method (default) or planner")
      ->check(CLI::IsMember({"method", "planner"}));
  compare->add_option("--metric", compare_metric,
                      "run field or dotted path (default throughput_per_min)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }

  try {
    const Registries& reg = registries;
    if (*run) {
      ropt.progress = !quiet && ::isatty(2);
      return cmd_run(reg, config, ropt, shard);
    }
    if (*validate) return cmd_validate(reg, config);
    if (*list) return cmd_list(reg);
    if (*map) return cmd_map(map_spec, size, grid_only);
    if (*tables) return cmd_tables(results_path, format);
    if (*merge) return cmd_merge(inputs, out);
    if (*check) return cmd_check(results_path, baseline, tolerance, same_seeds);
    if (*plan)
      return run_plan_command(map_spec, scen, k, planner, seconds, out, planner_params,
                              replay_file);
    if (*scen_cmd) return run_scen_command(map_spec, scen_robots, scen_count, scen_seed, out);
    if (*replay) return run_replay_command(results_path, out, at);
    if (*compare) return cmd_compare(compare_inputs, compare_baseline, compare_metric, compare_by);
  } catch (const InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
