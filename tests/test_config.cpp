// Config parsing and its bad-input messages (issue 2, DESIGN.md §4).
#include <catch2/catch.hpp>

#include "builtin_registries.hpp"
#include "config.hpp"
#include "test_paths.hpp"
#include "util/input_error.hpp"

using namespace m2m;
using Catch::Matchers::Contains;

namespace {

ExperimentConfig parse(const std::string& text) {
  static const BuiltinRegistries reg;
  return parse_config(text, "cfg.yaml", reg);
}

std::string error_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("A config expands into the cartesian product of its sweep, seeds innermost", "[config]") {
  const ExperimentConfig c = parse(
      "name: t\nseeds: 2\nticks: 50\n"
      "sweep: {map: [restricted, open], density: [0.3, 0.6], agents: [10], method: [nearest]}\n");
  CHECK(c.ticks == 50);
  CHECK(c.seeds == std::vector<std::uint64_t>{1, 2});
  CHECK(c.tasks.release_per_tick == 4);
  CHECK(c.tasks.max_active == 120);
  CHECK(c.tasks.skus == 30);
  CHECK(c.planner == "pbs");
  const auto runs = expand_runs(c);
  REQUIRE(runs.size() == 8);
  CHECK(runs[0].key() == "restricted|0.3|10|nearest|1");
  CHECK(runs[1].key() == "restricted|0.3|10|nearest|2");
  CHECK(runs[2].key() == "restricted|0.6|10|nearest|1");
  CHECK(runs[7].key() == "open|0.6|10|nearest|2");
  CHECK(c.resolved["sweep"]["map"] == nlohmann::json({"restricted", "open"}));
  CHECK(c.resolved["planner"]["name"] == "pbs");
}

TEST_CASE("Explicit seed lists and the demo config", "[config]") {
  CHECK(parse("seeds: [3, 9]\nsweep: {method: nearest}\n").seeds ==
        std::vector<std::uint64_t>{3, 9});
  static const BuiltinRegistries reg;
  const ExperimentConfig demo = load_config(test::source_dir() + "/configs/demo.yaml", reg);
  CHECK_FALSE(expand_runs(demo).empty());
}

TEST_CASE("Config syntax error names the file and line", "[config][errors]") {
  CHECK_THAT(error_of("name: x\nsweep: {map: [restricted\nticks: 3\n"),
             Contains("cfg.yaml:") && Contains("YAML syntax error"));
}

TEST_CASE("Unknown config key suggests the nearest valid one", "[config][errors]") {
  CHECK_THAT(error_of("name: x\ntick: 100\n"), Contains("cfg.yaml:2") &&
                                                   Contains("unknown key 'tick'") &&
                                                   Contains("did you mean 'ticks'"));
  CHECK_THAT(error_of("sweep: {maps: [restricted]}\n"),
             Contains("unknown key 'sweep.maps'") && Contains("did you mean 'map'"));
}

TEST_CASE("Wrong type in a config", "[config][errors]") {
  CHECK_THAT(error_of("ticks: lots\n"),
             Contains("cfg.yaml:1") && Contains("'ticks'") && Contains("expected an integer"));
  CHECK_THAT(error_of("sweep: {agents: [ten]}\n"),
             Contains("'sweep.agents[0]'") && Contains("expected a robot count"));
}

TEST_CASE("A boolean that is not one", "[config][errors]") {
  CHECK_THAT(error_of("deadlock_breaking: maybe\n"),
             Contains("'deadlock_breaking'") && Contains("expected true or false"));
  CHECK_FALSE(parse("deadlock_breaking: false\nsweep: {method: nearest}\n").deadlock_breaking);
}

TEST_CASE("Density outside (0, 1)", "[config][errors]") {
  CHECK_THAT(error_of("sweep: {density: [0.3, 1.5]}\n"),
             Contains("cfg.yaml:1") && Contains("'sweep.density[1]'") &&
                 Contains("expected a density in (0, 1), got 1.5"));
  CHECK_THAT(error_of("sweep: {density: 0}\n"), Contains("expected a density in (0, 1)"));
}

TEST_CASE("More agents than home and free cells", "[config][errors]") {
  // 94 robots fit (the 94th parks on a free travel cell); 301 do not.
  CHECK(parse("sweep: {map: [restricted], agents: [94], method: [nearest]}\n").agents ==
        std::vector<int>{94});
  CHECK_THAT(error_of("sweep: {map: [restricted], agents: [301], method: [nearest]}\n"),
             Contains("'sweep.agents'") &&
                 Contains("301 robots do not fit the 93 home cells and 207 free travel cells"));
}

TEST_CASE("Unknown map or method name", "[config][errors]") {
  CHECK_THAT(error_of("sweep: {map: [restricterd], method: [nearest]}\n"),
             Contains("'sweep.map'") && Contains("restricterd"));
  CHECK_THAT(error_of("sweep: {method: [m2n]}\n"),
             Contains("'sweep.method[0]'") && Contains("unknown method 'm2n'"));
  CHECK_THAT(error_of("sweep: {method: [nearest]}\nplanner: pbz\n"),
             Contains("unknown planner 'pbz'") && Contains("did you mean 'pbs'"));
}

TEST_CASE("Method parameters are checked by name, type and range", "[config][errors]") {
  CHECK_THAT(error_of("sweep: {method: [nearest]}\nmethods: {nearest: {beta: 2}}\n"),
             Contains("unknown key 'methods.nearest.beta'"));
  CHECK_THAT(error_of("sweep: {method: [nearest]}\nmethods: {nearset: {}}\n"),
             Contains("'methods.nearset'") && Contains("did you mean 'nearest'"));
  // Incremental M2M's keys (issue 23): on an allocator without the mode, and out of range.
  CHECK_THAT(error_of("sweep: {method: [central]}\nmethods: {central: {incremental: true}}\n"),
             Contains("cfg.yaml:2") && Contains("unknown key 'methods.central.incremental'") &&
                 Contains("takes no parameters"));
  CHECK_THAT(error_of("sweep: {method: [m2m]}\nmethods: {m2m: {lns_per_change: 0}}\n"),
             Contains("'methods.m2m.lns_per_change'") && Contains("[1, 1000000]"));
  CHECK_THAT(error_of("sweep: {method: [m2m]}\nmethods: {m2m: {candidates: 0}}\n"),
             Contains("'methods.m2m.candidates'") && Contains("[1, 1000000]"));
  CHECK_THAT(error_of("sweep: {method: [lns-pbs]}\nmethods: {lns-pbs: {candidates: 8}}\n"),
             Contains("unknown key 'methods.lns-pbs.candidates'"));
  CHECK_THAT(error_of("sweep: {method: [nearest]}\nmethods: {nearest: {order: first}}\n"),
             Contains("'methods.nearest.order'") && Contains("global, robot"));
}

TEST_CASE("A method variant BASE@LABEL runs BASE with its own parameters", "[config]") {
  const ExperimentConfig c = parse(
      "seeds: 1\nticks: 50\nsweep: {method: [m2m, m2m@beta1]}\n"
      "methods: {m2m@beta1: {beta: 1}}\n");
  CHECK(method_allocator("m2m@beta1") == "m2m");
  CHECK(method_allocator("lns-pbs") == "lns-pbs");
  CHECK(c.resolved["methods"]["m2m@beta1"]["beta"] == 1);
  CHECK(c.resolved["methods"]["m2m"]["beta"] == 3);
  CHECK(expand_runs(c)[1].method == "m2m@beta1");
  CHECK_THAT(error_of("sweep: {method: [m2n@beta1]}\n"),
             Contains("unknown method 'm2n@beta1'") && Contains("did you mean 'm2m'"));
  CHECK_THAT(error_of("sweep: {method: [nearest@x]}\nmethods: {nearest@x: {beta: 1}}\n"),
             Contains("methods.nearest@x"));
}
