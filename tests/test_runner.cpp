// Sweeps: parallel workers, shards and merge, resume, regression checks (issue 6), and crash
// safety of the m2m command under SIGKILL (issue 7).
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "builtin_registries.hpp"
#include "config.hpp"
#include "regression_check.hpp"
#include "results.hpp"
#include "runner.hpp"
#include "test_paths.hpp"

using namespace m2m;
namespace fs = std::filesystem;

namespace {

const Registries& registries() {
  static const BuiltinRegistries reg;
  return reg;
}

const char* kSweep =
    "name: runner-test\nseeds: [1, 2]\nticks: 150\n"
    "sweep: {map: [restricted], density: [0.3, 0.6], agents: [12], method: [nearest]}\n";

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("m2m_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

SweepOutcome sweep(const ExperimentConfig& c, const std::string& out, int jobs, int k = 1,
                   int n = 1, bool resume = false) {
  RunnerOptions o;
  o.output = out;
  o.jobs = jobs;
  o.shard_k = k;
  o.shard_n = n;
  o.resume = resume;
  o.summaries = false;
  return run_sweep(c, o, registries());
}

ExperimentConfig config(const std::string& text) {
  return parse_config(text, "sweep.yaml", registries());
}

}  // namespace

TEST_CASE("Sweeps are deterministic across repeats and worker counts", "[runner]") {
  const fs::path d = temp_dir("determinism");
  const ExperimentConfig c = config(kSweep);
  const SweepOutcome a = sweep(c, (d / "a.json").string(), 1);
  const SweepOutcome b = sweep(c, (d / "b.json").string(), 2);
  const SweepOutcome again = sweep(c, (d / "c.json").string(), 1);
  REQUIRE(a.runs_done == 4);
  REQUIRE(a.runs_failed == 0);
  CHECK(without_timings(read_results((d / "a.json").string())) ==
        without_timings(read_results((d / "b.json").string())));
  CHECK(without_timings(a.document).dump() == without_timings(again.document).dump());
  REQUIRE(a.document["tables"].size() == 2);
  CHECK(a.document["tables"][0]["runs"] == 2);
  fs::remove_all(d);
}

TEST_CASE("Shards merge to the result of one local sweep", "[runner]") {
  const fs::path d = temp_dir("shards");
  const ExperimentConfig c = config(kSweep);
  const SweepOutcome full = sweep(c, (d / "full.json").string(), 1);
  std::vector<nlohmann::json> parts;
  std::vector<std::string> names;
  for (int k = 1; k <= 3; ++k) {
    const std::string p = (d / ("part" + std::to_string(k) + ".json")).string();
    const SweepOutcome s = sweep(c, p, 1, k, 3);
    CHECK(s.runs_total == (k == 1 ? 2 : 1));
    parts.push_back(read_results(p));
    names.push_back(p);
  }
  const nlohmann::json merged = merge_results(parts, names);
  CHECK(without_timings(merged) == without_timings(full.document));
  fs::remove_all(d);
}

TEST_CASE("Sweeps that differ only in their seeds merge to the sweep over all of them",
          "[runner]") {
  const fs::path d = temp_dir("seed_merge");
  const SweepOutcome full = sweep(config(kSweep), (d / "full.json").string(), 1);
  std::vector<nlohmann::json> parts;
  std::vector<std::string> names;
  for (const std::string seed : {"2", "1"}) {
    std::string one = kSweep;
    one.replace(one.find("seeds: [1, 2]"), 13, "seeds: [" + seed + "]");
    const std::string p = (d / ("seed" + seed + ".json")).string();
    sweep(config(one), p, 1);
    parts.push_back(read_results(p));
    names.push_back(p);
  }
  CHECK(without_timings(merge_results(parts, names)) == without_timings(full.document));
  // Any other difference still refuses, naming the file.
  std::string longer = kSweep;
  longer.replace(longer.find("ticks: 150"), 10, "ticks: 160");
  const std::string p = (d / "longer.json").string();
  sweep(config(longer), p, 1);
  parts.push_back(read_results(p));
  names.push_back(p);
  CHECK_THROWS_WITH(merge_results(parts, names),
                    Catch::Matchers::Contains("longer.json") &&
                        Catch::Matchers::Contains("differs from that of") &&
                        Catch::Matchers::Contains("in 'ticks'"));
  fs::remove_all(d);
}

TEST_CASE("Sweeps that differ in their conditions and variants merge to the sweep over all of them",
          "[runner]") {
  // One density per part, and the second part alone defines a variant: the union is the sweep
  // over both densities and both methods, in the order the parts list them.
  const char* both =
      "name: runner-test\nseeds: [1, 2]\nticks: 150\n"
      "sweep: {map: [restricted], density: [0.3, 0.6], agents: [12], method: [nearest, "
      "m2m@beta1]}\nmethods: {m2m@beta1: {beta: 1}}\n";
  const char* low =
      "name: runner-test\nseeds: [1, 2]\nticks: 150\n"
      "sweep: {map: [restricted], density: [0.3], agents: [12], method: [nearest]}\n";
  const char* high =
      "name: runner-test\nseeds: [2, 1]\nticks: 150\n"
      "sweep: {map: [restricted], density: [0.6], agents: [12], method: [nearest, m2m@beta1]}\n"
      "methods: {m2m@beta1: {beta: 1}}\n";
  const fs::path d = temp_dir("condition_merge");
  const SweepOutcome full = sweep(config(both), (d / "full.json").string(), 1);
  const SweepOutcome a = sweep(config(low), (d / "low.json").string(), 1);
  const SweepOutcome b = sweep(config(high), (d / "high.json").string(), 1);
  REQUIRE(full.runs_done == 8);
  const nlohmann::json merged = merge_results({a.document, b.document}, {"low.json", "high.json"});
  REQUIRE(merged["runs"].size() == 6);  // density 0.3 x m2m@beta1 was in neither part
  CHECK(merged["config"]["sweep"]["density"] == nlohmann::json::array({0.3, 0.6}));
  CHECK(merged["config"]["sweep"]["method"] == nlohmann::json::array({"nearest", "m2m@beta1"}));
  CHECK(merged["config"]["seeds"] == nlohmann::json::array({1, 2}));
  // Every merged run is the full sweep's run of the same key, and in the full sweep's order.
  const nlohmann::json full_runs = without_timings(full.document)["runs"];
  std::vector<nlohmann::json> expected;
  for (const auto& r : full_runs)
    if (!(r["density"] == 0.3 && r["method"] == "m2m@beta1")) expected.push_back(r);
  CHECK(without_timings(merged)["runs"] == nlohmann::json(expected));
  CHECK(merged["config"]["methods"]["m2m@beta1"] ==
        full.document["config"]["methods"]["m2m@beta1"]);
  // A variant defined differently in two parts refuses.
  std::string other = high;
  other.replace(other.find("beta: 1"), 7, "beta: 2");
  const SweepOutcome c = sweep(config(other), (d / "other.json").string(), 1);
  CHECK_THROWS_WITH(merge_results({b.document, c.document}, {"high.json", "other.json"}),
                    Catch::Matchers::Contains("other.json") &&
                        Catch::Matchers::Contains("in 'methods.m2m@beta1'"));
  fs::remove_all(d);
}

TEST_CASE("Resume skips finished runs and repeats none", "[runner]") {
  const fs::path d = temp_dir("resume");
  const ExperimentConfig c = config(kSweep);
  const std::string out = (d / "r.json").string();
  const SweepOutcome full = sweep(c, (d / "full.json").string(), 1);
  // An interrupted sweep: the file holds the first finished run only.
  nlohmann::json partial = full.document;
  partial["runs"].erase(partial["runs"].begin() + 1, partial["runs"].end());
  write_json_atomic(out, partial);
  const SweepOutcome resumed = sweep(c, out, 2, 1, 1, true);
  CHECK(resumed.runs_skipped == 1);
  CHECK(resumed.runs_done == 3);
  CHECK(without_timings(read_results(out)) == without_timings(full.document));
  const SweepOutcome again = sweep(c, out, 1, 1, 1, true);
  CHECK(again.runs_done == 0);
  CHECK(again.runs_skipped == 4);
  fs::remove_all(d);
}

TEST_CASE("Resume extends a sweep and refuses runs made with other settings", "[runner]") {
  const fs::path d = temp_dir("resume_settings");
  const std::string out = (d / "r.json").string();
  // One seed, then the same sweep with two seeds and a name of its own: the first run is reused,
  // and the file ends equal to a fresh two-seed sweep.
  std::string one_seed = kSweep;
  one_seed.replace(one_seed.find("seeds: [1, 2]"), 13, "seeds: [1]");
  sweep(config(one_seed), out, 1);
  std::string renamed = kSweep;
  renamed.replace(renamed.find("runner-test"), 11, "other-name");
  const SweepOutcome extended = sweep(config(renamed), out, 1, 1, 1, true);
  CHECK(extended.runs_skipped == 2);
  CHECK(extended.runs_done == 2);
  const SweepOutcome fresh = sweep(config(renamed), (d / "fresh.json").string(), 1);
  CHECK(without_timings(read_results(out)) == without_timings(fresh.document));
  // Runs of the file outside the sweep (here: density 0.6) are left out.
  std::string narrower = kSweep;
  narrower.replace(narrower.find("[0.3, 0.6]"), 10, "[0.3]");
  const SweepOutcome narrowed = sweep(config(narrower), out, 1, 1, 1, true);
  CHECK(narrowed.runs_done == 0);
  CHECK(read_results(out)["runs"].size() == 2);
  // Other ticks: the file's runs cannot be reused.
  std::string longer = kSweep;
  longer.replace(longer.find("ticks: 150"), 10, "ticks: 160");
  CHECK_THROWS_WITH(sweep(config(longer), out, 1, 1, 1, true),
                    Catch::Matchers::Contains("r.json") &&
                        Catch::Matchers::Contains("cannot resume: its runs were made with a "
                                                  "different 'ticks'"));
  fs::remove_all(d);
}

TEST_CASE("A deliberately worse result fails the regression check", "[runner]") {
  const ExperimentConfig c = config(kSweep);
  const SweepOutcome s = sweep(c, "", 1);
  const nlohmann::json& base = s.document;
  CHECK(check_against_baseline(base, base, 0.03).passed);
  nlohmann::json worse = base;
  for (auto& r : worse["runs"])
    r["throughput_per_min"] = r["throughput_per_min"].get<double>() * 0.9;
  worse["tables"] = aggregate_tables(worse["runs"]);
  const CheckReport r = check_against_baseline(worse, base, 0.03);
  CHECK_FALSE(r.passed);
  CHECK_THAT(r.text, Catch::Matchers::Contains("FAIL") && Catch::Matchers::Contains("-10.0%"));
  CHECK(check_against_baseline(worse, base, 0.15).passed);
  nlohmann::json collided = base;
  collided["runs"][0]["collisions"] = 1;
  CHECK_FALSE(check_against_baseline(collided, base, 0.03).passed);
  nlohmann::json failed = base;
  failed["runs"][1]["status"] = "failed";
  failed["runs"][1]["error"] = "boom";
  CHECK_FALSE(check_against_baseline(failed, base, 0.03).passed);
}

TEST_CASE("The same-seeds check takes a rerun run by run within the committed cell's CI", "[runner]") {
  const SweepOutcome s = sweep(config(kSweep), "", 1);
  nlohmann::json base = s.document;
  // Cell rho = 0.3 gets 100 and 102 tasks/min: std sqrt(2), n = 2, so its 95% CI half-width is
  // t(0.975, 1) x sqrt(2) / sqrt(2) = 12.7062.
  for (auto& r : base["runs"])
    if (r["density"].get<double>() == 0.3)
      r["throughput_per_min"] = r["seed"].get<int>() == 1 ? 100.0 : 102.0;
  base["tables"] = aggregate_tables(base["runs"]);
  auto rerun_of_seed1 = [&](double throughput) {
    nlohmann::json rerun = base;
    rerun["runs"] = nlohmann::json::array();
    for (const auto& r : base["runs"])
      if (r["density"].get<double>() == 0.3 && r["seed"].get<int>() == 1) {
        rerun["runs"].push_back(r);
        rerun["runs"].back()["throughput_per_min"] = throughput;
      }
    rerun["tables"] = aggregate_tables(rerun["runs"]);
    return rerun;
  };
  CHECK(check_same_seeds(rerun_of_seed1(100.0), base, "base.json").passed);
  CHECK(check_same_seeds(rerun_of_seed1(112.70), base, "base.json").passed);
  const CheckReport far = check_same_seeds(rerun_of_seed1(112.71), base, "base.json");
  CHECK_FALSE(far.passed);
  CHECK_THAT(far.text, Catch::Matchers::Contains("FAIL") && Catch::Matchers::Contains("+-12.706") &&
                           Catch::Matchers::Contains("check: 0 passed, 1 failed"));
  // A run the committed file does not hold fails; so does a run that collided.
  nlohmann::json other_seed = rerun_of_seed1(100.0);
  other_seed["runs"][0]["seed"] = 3;
  CHECK_THAT(check_same_seeds(other_seed, base, "base.json").text,
             Catch::Matchers::Contains("not in base.json"));
  nlohmann::json collided = rerun_of_seed1(100.0);
  collided["runs"][0]["collisions"] = 2;
  CHECK_FALSE(check_same_seeds(collided, base, "base.json").passed);
  // Another setting than the extent is bad input, naming it.
  nlohmann::json longer = rerun_of_seed1(100.0);
  longer["config"]["ticks"] = 160;
  CHECK_THROWS_WITH(check_same_seeds(longer, base, "base.json"),
                    Catch::Matchers::Contains("base.json") && Catch::Matchers::Contains("'ticks'"));
}

namespace {

// Starts `m2m run` and sends it `signal` once `lines` run summaries have appeared on its stdout
// (event-driven: no sleeping, no timing). Returns the exit status of the child.
int run_and_kill(const std::string& config_path, const std::string& out, int lines,
                 int signal = SIGKILL, int second_signal = 0) {
  int fds[2];
  REQUIRE(::pipe(fds) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::dup2(fds[1], 1);
    ::close(fds[0]);
    const std::string cli = test::cli_path();
    ::execl(cli.c_str(), cli.c_str(), "run", config_path.c_str(), "-o", out.c_str(), "-j", "1",
            "--quiet", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  FILE* child_out = ::fdopen(fds[0], "r");
  char buf[1024];
  int seen = 0;
  while (seen < lines && std::fgets(buf, sizeof buf, child_out)) ++seen;
  ::kill(pid, signal);
  // A different signal, so that the kernel cannot merge it with the first while it is pending.
  if (second_signal != 0) ::kill(pid, second_signal);
  while (std::fgets(buf, sizeof buf, child_out)) {  // drain until the child exits
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  std::fclose(child_out);
  return status;
}

}  // namespace

TEST_CASE("A sweep killed with SIGKILL resumes to the uninterrupted result", "[runner][crash]") {
  const fs::path d = temp_dir("sigkill");
  const std::string cfg = (d / "sweep.yaml").string();
  std::ofstream(cfg) << kSweep;
  const ExperimentConfig c = config(kSweep);
  const SweepOutcome full = sweep(c, (d / "full.json").string(), 1);
  for (int lines = 1; lines <= 3; ++lines) {
    INFO("killed after " << lines << " runs");
    const std::string out = (d / ("k" + std::to_string(lines) + ".json")).string();
    const int status = run_and_kill(cfg, out, lines);
    CHECK(WIFSIGNALED(status));
    // Whatever moment the kill came at, the file is complete JSON holding the finished runs.
    const nlohmann::json partial = read_results(out);
    CHECK(partial["runs"].size() >= static_cast<std::size_t>(lines));
    for (const auto& e : fs::directory_iterator(d))
      CHECK(e.path().string().find(".tmp.") == std::string::npos);
    const SweepOutcome resumed = sweep(c, out, 1, 1, 1, true);
    CHECK(resumed.runs_skipped + resumed.runs_done == 4);
    CHECK(without_timings(read_results(out)) == without_timings(full.document));
  }
  fs::remove_all(d);
}

TEST_CASE("SIGINT finishes the run in progress, writes it, and exits cleanly", "[runner][crash]") {
  const fs::path d = temp_dir("sigint");
  const std::string cfg = (d / "sweep.yaml").string();
  // Longer runs than kSweep's, so that the signal lands while the second run is in progress.
  std::string longer = kSweep;
  longer.replace(longer.find("ticks: 150"), 10, "ticks: 900");
  std::ofstream(cfg) << longer;
  const std::string out = (d / "i.json").string();
  const int status = run_and_kill(cfg, out, 1, SIGINT);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 1);  // "stopped early: rerun with --resume to finish"
  const nlohmann::json partial = read_results(out);
  CHECK(partial["runs"].size() >= 1);
  CHECK(partial["runs"].size() < 4);
  for (const auto& r : partial["runs"]) CHECK(r["status"] == "ok");
  for (const auto& e : fs::directory_iterator(d))
    CHECK(e.path().string().find(".tmp.") == std::string::npos);
  const ExperimentConfig c = config(longer);
  const SweepOutcome resumed = sweep(c, out, 1, 1, 1, true);
  CHECK(resumed.runs_skipped + resumed.runs_done == 4);
  const SweepOutcome full = sweep(c, (d / "full.json").string(), 1);
  CHECK(without_timings(read_results(out)) == without_timings(full.document));
  fs::remove_all(d);
}

TEST_CASE("A second stop signal quits at once, leaving a whole results file", "[runner][crash]") {
  const fs::path d = temp_dir("sigint2");
  const std::string cfg = (d / "sweep.yaml").string();
  // Runs far longer than the test may take: only the second signal can end the second one early.
  std::string longer = kSweep;
  longer.replace(longer.find("ticks: 150"), 10, "ticks: 900");
  longer.replace(longer.find("seeds: [1, 2]"), 13, "seeds: [1, 2, 3, 4, 5, 6, 7, 8, 9, 10]");
  std::ofstream(cfg) << longer;
  const std::string out = (d / "q.json").string();
  const int status = run_and_kill(cfg, out, 1, SIGINT, SIGTERM);
  REQUIRE(WIFEXITED(status));
  CHECK(WEXITSTATUS(status) == 130);
  const nlohmann::json partial = read_results(out);
  CHECK(partial["runs"].size() >= 1);
  CHECK(partial["runs"].size() < 20);
  for (const auto& e : fs::directory_iterator(d))
    CHECK(e.path().string().find(".tmp.") == std::string::npos);
  fs::remove_all(d);
}
