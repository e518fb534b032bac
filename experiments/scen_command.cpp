#include "scen_command.hpp"

#include <filesystem>
#include <fstream>
#include <iostream>

#include "grid/layouts.hpp"
#include "grid/map_io.hpp"
#include "mapf/scen.hpp"
#include "util/input_error.hpp"
#include "util/rng.hpp"

namespace m2m {

namespace {

std::ofstream open_for_writing(const std::filesystem::path& path) {
  std::ofstream out(path);
  if (!out) throw InputError(path.string() + ": cannot open for writing");
  return out;
}

}  // namespace

int run_scen_command(const std::string& map, int n, int count, std::uint64_t seed,
                     const std::string& out_dir) {
  const LoadedMap loaded = load_map_spec(map);
  const Grid& grid = loaded.grid;
  const std::string stem = std::filesystem::path(grid.name).stem().string();
  const std::filesystem::path dir(out_dir);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(out_dir + ": cannot create the directory (" + ec.message() + ")");
  const std::string map_file = stem + ".map";
  {
    std::ofstream out = open_for_writing(dir / map_file);
    write_movingai_map(out, grid);
  }
  for (int i = 1; i <= count; ++i) {
    Rng rng(derive_seed(seed, static_cast<std::uint64_t>(i)));
    const PlanningProblem p = random_home_to_endpoint(grid, n, rng, map);
    const std::filesystem::path path =
        dir / (stem + "-" + std::to_string(n) + "-" + std::to_string(i) + ".scen");
    std::ofstream out = open_for_writing(path);
    write_scen(out, grid, map_file, p.starts, p.goals);
    std::cout << path.string() << '\n';
  }
  return 0;
}

}  // namespace m2m
