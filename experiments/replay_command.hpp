#pragma once
// `m2m replay FILE -o PAGE.html [--at TICK]`: checks a replay file (replay/replay_format.hpp) and
// writes one self-contained HTML page that plays it (the viewer of experiments/viewer/, with the
// replay embedded as base64: no network, no files beside it, opens from file://;
// PAGE.html#t=TICK opens at a tick). `--at TICK` prints the state at that tick as JSON on stdout
// (robots' cells, phases and goals, the items), what the browser test compares the page with.
#include <cstdint>
#include <string>

namespace m2m {

// The page for a replay's bytes with stored segments (encode_replay(replay, false)): the page reads
// them without checking them again and without an inflater.
std::string viewer_page(const std::string& replay_bytes, const std::string& title);

std::string base64(const std::string& bytes);

int run_replay_command(const std::string& file, const std::string& out_path, std::int64_t at);

}  // namespace m2m
