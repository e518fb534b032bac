// The m2m command's exit codes and messages on bad input (DESIGN.md §4: exit code 2, one clear
// message naming the file and what was expected; no crash, no half-written file).
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_paths.hpp"

namespace fs = std::filesystem;
using Catch::Matchers::Contains;

namespace {

struct Outcome {
  int code = -1;
  std::string err;
};

Outcome run_cli(const std::string& args) {
  const fs::path err = fs::temp_directory_path() / ("m2m_cli_err_" + std::to_string(::getpid()));
  const std::string cmd =
      "'" + m2m::test::cli_path() + "' " + args + " >/dev/null 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream in(err);
  std::stringstream s;
  s << in.rdbuf();
  o.err = s.str();
  fs::remove(err);
  return o;
}

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path p =
      fs::temp_directory_path() / ("m2m_cli_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p) << text;
  return p;
}

}  // namespace

TEST_CASE("Bad input exits with code 2 and one message", "[cli]") {
  const Outcome missing = run_cli("validate /nonexistent/cfg.yaml");
  CHECK(missing.code == 2);
  CHECK_THAT(missing.err, Contains("/nonexistent/cfg.yaml") && Contains("cannot open"));

  const fs::path bad = write_temp("bad.yaml", "ticks: 10\nsweep: {density: [2]}\n");
  const Outcome range = run_cli("run '" + bad.string() + "' -o /tmp/never_written.json");
  CHECK(range.code == 2);
  CHECK_THAT(range.err, Contains("bad.yaml:2") && Contains("expected a density in (0, 1)"));
  CHECK_FALSE(fs::exists("/tmp/never_written.json"));

  const Outcome map = run_cli("map no_such_layout");
  CHECK(map.code == 2);
  CHECK_THAT(map.err, Contains("no_such_layout"));

  const fs::path good =
      write_temp("good.yaml", "ticks: 10\nsweep: {method: [nearest], agents: [2]}\n");
  CHECK(run_cli("run '" + good.string() + "' --shard 3/2").code == 2);
  CHECK(run_cli("run '" + good.string() + "' --jobs 0").code == 2);
  CHECK(run_cli("frobnicate").code == 2);
  CHECK(run_cli("tables '" + good.string() + "'").code == 2);  // not a results file
  fs::remove(bad);
  fs::remove(good);
}

TEST_CASE("validate and list succeed on good input", "[cli]") {
  CHECK(run_cli("validate '" + m2m::test::source_dir() + "/configs/demo.yaml'").code == 0);
  CHECK(run_cli("list").code == 0);
  CHECK(run_cli("map restricted --grid").code == 0);
}

TEST_CASE("m2m compare: bad input exits with code 2 naming what is missing", "[cli][compare]") {
  const std::string run_a =
      R"({"map": "restricted", "density": 0.3, "agents": 40, "planner": "pbs", "method": "a",
          "seed": 1, "status": "ok", "throughput_per_min": 100.0})";
  const std::string run_b =
      R"({"map": "restricted", "density": 0.3, "agents": 40, "planner": "pbs", "method": "b",
          "seed": 2, "status": "ok", "throughput_per_min": 101.0})";
  const fs::path file = write_temp(
      "cmp.json", R"({"schema": "m2m.results.v1", "runs": [)" + run_a + "," + run_b + "]}");
  const Outcome absent = run_cli("compare '" + file.string() + "' --baseline m2m");
  CHECK(absent.code == 2);
  CHECK_THAT(absent.err, Contains("cmp.json") && Contains("baseline method 'm2m'") &&
                             Contains("methods: a, b"));
  const Outcome no_common = run_cli("compare '" + file.string() + "' --baseline a");
  CHECK(no_common.code == 2);
  CHECK_THAT(no_common.err, Contains("no common seeds of 'b' (seeds 2) and the baseline 'a'"));
  const Outcome metric =
      run_cli("compare '" + file.string() + "' --baseline a --metric utilization.idle");
  CHECK(metric.code == 2);
  CHECK_THAT(metric.err, Contains("no successful run has the metric 'utilization.idle'"));

  const fs::path v2 = write_temp("v2.json", R"({"schema": "m2m.results.v2", "runs": []})");
  const Outcome schema = run_cli("compare '" + v2.string() + "' --baseline a");
  CHECK(schema.code == 2);
  CHECK_THAT(schema.err, Contains("v2.json") && Contains("m2m.results.v1"));
  fs::remove(file);
  fs::remove(v2);
}
