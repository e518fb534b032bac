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

TEST_CASE("A planner parameter out of range exits with code 2 naming it", "[cli][ecbs]") {
  const fs::path bad = write_temp("ecbs_w.yaml", "ticks: 10\nplanner: {name: ecbs, w: 0.9}\n");
  const Outcome o = run_cli("validate '" + bad.string() + "'");
  CHECK(o.code == 2);
  CHECK_THAT(o.err, Contains("ecbs_w.yaml") && Contains("planner.w") && Contains("[1, 10]"));
}
