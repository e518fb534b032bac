// Bad map input (issue 2, "Bad input"): one case per test, each asserting the exception type and
// the parts of the message a user needs: the file, the line and what was expected.
#include <unistd.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "grid/layouts.hpp"
#include "grid/map_io.hpp"
#include "util/input_error.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Contains;

// A fresh directory under the system's temp directory, removed at the end of the test.
class TempDir {
 public:
  explicit TempDir(const std::string& tag)
      : path_(fs::temp_directory_path() /
              ("m2m_map_errors_" + tag + "_" + std::to_string(::getpid()))) {
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  std::string write(const std::string& name, const std::string& text) const {
    const std::string p = (path_ / name).string();
    std::ofstream(p, std::ios::binary) << text;
    return p;
  }
  std::string path(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

// The message of the InputError `f` throws ("" if it throws nothing).
template <typename F>
std::string error_of(F f) {
  try {
    f();
  } catch (const m2m::InputError& e) {
    return e.what();
  }
  return "";
}

const char* kHeader = "4, 5, 2, 2, 1\n\n";

}  // namespace

TEST_CASE("map error: file missing", "[maps][map_errors]") {
  TempDir dir("missing");
  const std::string p = dir.path("nope.map");
  REQUIRE_THROWS_AS(m2m::load_map_file(p), m2m::InputError);
  CHECK(error_of([&] { m2m::load_map_file(p); }) == p + ": map file not found");
}

TEST_CASE("map error: path is not a readable file", "[maps][map_errors]") {
  TempDir dir("unreadable");
  const std::string p = dir.path("");
  REQUIRE_THROWS_AS(m2m::load_map_file(p), m2m::InputError);
  CHECK_THAT(error_of([&] { m2m::load_map_file(p); }),
             Contains(p) && Contains("is a directory, expected a map file"));
}

TEST_CASE("map error: empty file", "[maps][map_errors]") {
  TempDir dir("empty");
  const std::string p = dir.write("empty.map", "");
  const std::string msg = error_of([&] { m2m::load_map_file(p); });
  CHECK_THAT(msg, Contains(p + ":1: expected a map header"));
}

TEST_CASE("map error: unrecognised header", "[maps][map_errors]") {
  const std::string msg = error_of([] { m2m::parse_map_text("hello world\n.....", "h.map"); });
  CHECK_THAT(msg, Contains("h.map:1: unrecognised map header 'hello world'") &&
                      Contains("height, width, n_storage, n_station, max_robots") &&
                      Contains("rows,cols") && Contains("type octile"));
}

TEST_CASE("map error: paper header with a non-integer", "[maps][map_errors]") {
  const std::string msg = error_of([] { m2m::parse_map_text("4, 5, x, 2, 1\n\n@@@@@", "p.map"); });
  CHECK_THAT(msg, Contains("p.map:1: expected the header `height, width, n_storage, n_station, "
                           "max_robots` (five integers), got '4, 5, x, 2, 1'"));
}

TEST_CASE("map error: kiva header line", "[maps][map_errors]") {
  const std::string msg = error_of([] { m2m::parse_map_text("2,2\n4\nmany\n100\nee\nrs", "k"); });
  CHECK_THAT(msg,
             Contains("k:3: expected the number of agents (an integer)") && Contains("got 'many'"));
}

TEST_CASE("map error: MovingAI header line", "[maps][map_errors]") {
  const std::string msg =
      error_of([] { m2m::parse_map_text("type octile\nheight 2\nwide 3\nmap\n...\n...", "m"); });
  CHECK(msg == "m:3: expected `width W` in the MovingAI header, got 'wide 3'");
}

TEST_CASE("map error: ragged rows", "[maps][map_errors]") {
  TempDir dir("ragged");
  const std::string p = dir.write("ragged.map", std::string(kHeader) + "@@@@@\ne.e.\n.....\ns@s..");
  REQUIRE_THROWS_AS(m2m::load_map_file(p), m2m::InputError);
  CHECK(error_of([&] { m2m::load_map_file(p); }) ==
        p + ":4: grid row 1 has 4 cells; expected 5 (the width in the header)");
}

TEST_CASE("map error: unknown cell character", "[maps][map_errors]") {
  const std::string msg = error_of(
      [] { m2m::parse_map_text(std::string(kHeader) + "@@@@@\ne.e.r\n..x..\ns@s..", "u.map"); });
  CHECK(msg == "u.map:5: column 3: unknown cell character 'x'; expected one of @ e s r .");
}

TEST_CASE("map error: too few rows", "[maps][map_errors]") {
  const std::string msg = error_of(
      [] { m2m::parse_map_text(std::string(kHeader) + "@@@@@\ne.e.r\n.....\n", "f.map"); });
  CHECK(msg == "f.map:6: expected 4 grid rows (the height in the header) but found 3");
}

TEST_CASE("map error: too many rows", "[maps][map_errors]") {
  const std::string msg = error_of([] {
    m2m::parse_map_text(std::string(kHeader) + "@@@@@\ne.e.r\n.....\ns@s..\n.....", "f.map");
  });
  CHECK(msg == "f.map:7: expected 4 grid rows (the height in the header) but found 5");
}

TEST_CASE("map error: absurd size is rejected before allocating", "[maps][map_errors]") {
  CHECK(error_of([] { m2m::parse_map_text("5000, 10, 1, 1, 1\n\n", "big.map"); }) ==
        "big.map:1: map size 5000x10 is too large: at most 4096 rows and columns and 4000000 "
        "cells");
  CHECK_THAT(error_of([] { m2m::parse_map_text("4000,4000\n1\n1\n1\n", "big.map"); }),
             Contains("big.map:1: map size 4000x4000 is too large"));
  CHECK_THAT(error_of([] { m2m::parse_map_text("type octile\nheight 0\nwidth 3\nmap\n", "z"); }),
             Contains("z:2: the map size must be at least 1x1, got 0x3"));
}

TEST_CASE("map error: no storage cell", "[maps][map_errors]") {
  const std::string msg = error_of(
      [] { m2m::parse_map_text(std::string(kHeader) + "@@@@@\n....r\n.....\ns@s..", "n.map"); });
  CHECK_THAT(msg, Contains("n.map: the map has no storage cell ('e')"));
}

TEST_CASE("map error: no station cell", "[maps][map_errors]") {
  const std::string msg = error_of(
      [] { m2m::parse_map_text(std::string(kHeader) + "@@@@@\ne.e.r\n.....\n.@...", "n.map"); });
  CHECK_THAT(msg, Contains("n.map: the map has no station cell ('s')"));
}

TEST_CASE("map error: no home cell", "[maps][map_errors]") {
  const std::string msg = error_of(
      [] { m2m::parse_map_text(std::string(kHeader) + "@@@@@\ne.e..\n.....\ns@s..", "n.map"); });
  CHECK_THAT(msg, Contains("n.map: the map has no home cell ('r')"));
}

TEST_CASE("map error: endpoint unreachable from the others", "[maps][map_errors]") {
  TempDir dir("unreachable");
  // The station at row 3, col 4 is walled in.
  const std::string p =
      dir.write("walled.map", std::string(kHeader) + "@@@@@\r\ne.e.r\r\n...@@\r\ns@s@s");
  REQUIRE_THROWS_AS(m2m::load_map_file(p), m2m::InputError);
  CHECK(error_of([&] { m2m::load_map_file(p); }) ==
        p + ":6: station cell at row 3, col 4 cannot be reached from the storage cell at row 1, "
            "col 0; every endpoint must reach every other");
}

TEST_CASE("map error: kiva map whose rule leaves no storage", "[maps][map_errors]") {
  const std::string msg = error_of([] { m2m::parse_map_text("2,3\n3\n1\n1\nr..\neee", "k.map"); });
  CHECK_THAT(msg, Contains("k.map: the map has no storage cell ('e')"));
}

TEST_CASE("map error: unknown map name suggests the nearest layout", "[maps][map_errors]") {
  REQUIRE_THROWS_AS(m2m::load_map_spec("restrcted"), m2m::InputError);
  CHECK_THAT(error_of([] { m2m::load_map_spec("restrcted"); }),
             Contains("restrcted: unknown map") && Contains("did you mean 'restricted'?"));
  CHECK_THAT(error_of([] { m2m::load_map_spec("opentop"); }), Contains("did you mean 'open_top'?"));
}

TEST_CASE("map error: malformed layout size", "[maps][map_errors]") {
  CHECK(error_of([] { m2m::load_map_spec("open-61by100"); }) ==
        "open-61by100: expected a layout size HxW after 'open-' (e.g. open-61x100)");
  CHECK(error_of([] { m2m::load_map_spec("open", {}, "61"); }) ==
        "open: expected the size as HxW (e.g. 61x100), got '61'");
}

TEST_CASE("map error: layout too small", "[maps][map_errors]") {
  REQUIRE_THROWS_AS(m2m::make_layout("restricted", 13, 50), m2m::InputError);
  CHECK(error_of([] { m2m::make_layout("restricted", 13, 50); }) ==
        "restricted-13x50: size 13x50 is too small for the restricted layout: it needs at least "
        "4 columns and 14 rows (the wall row, 1 storage row, the 6-row home band and 6 dock rows "
        "at this width)");
  CHECK_THAT(error_of([] { m2m::load_map_spec("open_top-20x3"); }),
             Contains("open_top-20x3: size 20x3 is too small"));
  CHECK_NOTHROW(m2m::make_layout("restricted", 14, 50));
  CHECK_THAT(error_of([] { m2m::make_layout("open", 5000, 50); }), Contains("too large"));
}

TEST_CASE("A device is not read as a map", "[maps][errors]") {
  CHECK_THROWS_WITH(m2m::load_map_file("/dev/zero"),
                    Catch::Matchers::Contains("/dev/zero") &&
                        Catch::Matchers::Contains("not a regular file"));
}
