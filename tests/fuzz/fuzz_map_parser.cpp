// libFuzzer target: the map parsers (paper format, kiva, MovingAI), with and without validation.
// Any input must either parse or raise InputError; nothing else may escape (scripts/fuzz.sh).
#include <cstddef>
#include <cstdint>
#include <string>

#include "grid/map_io.hpp"
#include "util/input_error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  for (const bool validate : {false, true}) {
    m2m::MapOptions options;
    options.validate = validate;
    try {
      const m2m::LoadedMap map = m2m::parse_map_text(text, "fuzz.map", options);
      if (map.grid.size() != map.grid.height * map.grid.width) __builtin_trap();
    } catch (const m2m::InputError&) {
    }
  }
  return 0;
}
