#include "replay/replay_format.hpp"

#include <zlib.h>

#include <array>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "grid/map_io.hpp"
#include "util/atomic_file.hpp"
#include "util/input_error.hpp"

namespace m2m {

namespace {

constexpr char kFrameMarker = 'F';
constexpr char kTrailerMarker = 'E';
constexpr char kSegmentMarker = 'S';
constexpr std::int64_t kMaxSegmentBytes = std::int64_t{1} << 28;
constexpr std::uint64_t kMaxRobots = 1'000'000;
constexpr std::uint64_t kMaxSkus = 1'000'000;
constexpr std::uint64_t kMaxReplayBytes = std::uint64_t{1} << 30;

// Which of (robot, task, cell, cell2, sku, value) an event type stores, bit 0 = robot. Each stored
// field is a varint of value + 1, so that -1 ("none") is 0.
constexpr std::array<std::uint8_t, 10> kEventFields = {0, 54, 15, 2, 7, 23, 55, 32, 32, 32};
constexpr int kLastEventType = 9;

std::uint32_t fnv1a(std::string_view bytes) {
  std::uint32_t h = 2166136261u;
  for (const char c : bytes) {
    h ^= static_cast<unsigned char>(c);
    h *= 16777619u;
  }
  return h;
}

void put_varint(std::string& out, std::uint64_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<char>((v & 0x7f) | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<char>(v));
}

void put_u32(std::string& out, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

// Field k of an event, in the order of kEventFields' bits.
int& field(ReplayEvent& e, int k) {
  int* const fields[] = {&e.robot, &e.task, &e.cell, &e.cell2, &e.sku, &e.value};
  return *fields[k];
}

// The 4-bit move from a to b (0 wait, 1 N, 2 E, 3 S, 4 W), or -1 when b is not a neighbour.
int move_code(Cell a, Cell b, int width) {
  if (b == a) return 0;
  if (b == a - width) return 1;
  if (b == a + 1 && b % width != 0) return 2;
  if (b == a + width) return 3;
  if (b == a - 1 && a % width != 0) return 4;
  return -1;
}

class Reader {
 public:
  Reader(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}

  [[noreturn]] void fail(const std::string& what) const { fail_at(pos_, what); }
  [[noreturn]] void fail_at(std::size_t pos, const std::string& what) const {
    throw InputError(name_ + ": byte " + std::to_string(pos) +
                     (tick_ >= 0 ? " (tick " + std::to_string(tick_) + ")" : " (header)") + ": " +
                     what);
  }
  void need(std::size_t n, const char* what) const {
    if (bytes_.size() - pos_ < n)
      fail(std::string("truncated: the file ends inside ") + what + " (" +
           std::to_string(bytes_.size()) + " bytes in all)");
  }
  std::uint8_t byte(const char* what) {
    need(1, what);
    return static_cast<std::uint8_t>(bytes_[pos_++]);
  }
  std::uint32_t u32(const char* what) {
    need(4, what);
    std::uint32_t v = 0;
    for (int i = 0; i < 4; ++i)
      v |= std::uint32_t{static_cast<std::uint8_t>(bytes_[pos_ + i])} << (8 * i);
    pos_ += 4;
    return v;
  }
  std::uint64_t varint(const char* what) {
    const std::size_t start = pos_;
    std::uint64_t v = 0;
    for (int shift = 0; shift < 64; shift += 7) {
      const std::uint8_t b = byte(what);
      v |= std::uint64_t{b & 0x7fu} << shift;
      if (!(b & 0x80)) return v;
    }
    fail_at(start, std::string("malformed number in ") + what);
  }
  // A varint in [lo, hi]; `offset` is subtracted first (1 for fields where -1 means none).
  std::int64_t ranged(const char* what, std::int64_t lo, std::int64_t hi, std::int64_t offset = 0) {
    const std::size_t start = pos_;
    const std::uint64_t raw = varint(what);
    const std::int64_t v =
        raw > std::uint64_t{1} << 62 ? hi + 1 : static_cast<std::int64_t>(raw) - offset;
    if (v < lo || v > hi)
      fail_at(start, std::string(what) + " " + std::to_string(v) + " is outside [" +
                         std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v;
  }
  std::string_view take(std::size_t n, const char* what) {
    need(n, what);
    const std::string_view s = bytes_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  void checksum(std::size_t from) {
    segment_start_ = from;
    checksum();
  }
  void checksum() {
    const std::size_t end = pos_;
    const std::uint32_t want = fnv1a(bytes_.substr(segment_start_, end - segment_start_));
    const std::uint32_t got = u32("a checksum");
    if (got != want)
      fail_at(end, "checksum mismatch: the bytes from " + std::to_string(segment_start_) + " to " +
                       std::to_string(end) + " are corrupted" +
                       (tick_ >= 0 ? " (frames " + std::to_string(segment_tick_) + " to " +
                                         std::to_string(tick_) + ")"
                                   : ""));
    segment_start_ = pos_;
    segment_tick_ = tick_ + 1;
  }
  std::size_t pos() const { return pos_; }
  std::size_t size() const { return bytes_.size(); }
  void set_tick(std::int64_t t) { tick_ = t; }

 private:
  std::string_view bytes_;
  const std::string& name_;
  std::size_t pos_ = 0, segment_start_ = 0;
  std::int64_t tick_ = -1, segment_tick_ = 0;
};

ReplayInfo read_header(Reader& in, const std::string& name) {
  const std::string_view magic = in.size() >= 8 ? in.take(8, "the magic") : std::string_view();
  if (magic != std::string_view(kReplayMagic, 8))
    throw InputError(name + ": not an m2m replay (it does not start with \"M2MRPLAY\")");
  const std::uint32_t version = in.u32("the version");
  if (version > kReplayVersion)
    throw InputError(name + ": replay format version " + std::to_string(version) +
                     " is newer than this m2m reads (version " + std::to_string(kReplayVersion) +
                     "); use a newer m2m");
  if (version == 0) in.fail("replay format version 0 does not exist");
  ReplayInfo info;
  Grid& g = info.grid;
  g.height = static_cast<int>(in.ranged("the map height", 1, kMaxMapSide));
  g.width = static_cast<int>(in.ranged("the map width", 1, kMaxMapSide));
  if (g.size() > kMaxMapCells)
    in.fail("the map has more than " + std::to_string(kMaxMapCells) + " cells");
  const std::string_view chars = in.take(static_cast<std::size_t>(g.size()), "the map");
  for (std::size_t i = 0; i < chars.size(); ++i) {
    const char c = chars[i];
    if (std::strchr("@esr.", c) == nullptr || c == 0)
      in.fail_at(in.pos() - chars.size() + i,
                 "map cell " + std::to_string(i) + " is not one of '@ e s r .'");
    g.cells.push_back(static_cast<CellKind>(c));
  }
  finalize_grid(g);
  info.robots =
      static_cast<int>(in.ranged("the robot count", 0, static_cast<std::int64_t>(kMaxRobots)));
  info.skus = static_cast<int>(in.ranged("the SKU count", 0, static_cast<std::int64_t>(kMaxSkus)));
  info.keyframe_interval = static_cast<int>(in.ranged("the keyframe interval", 1, 1'000'000));
  info.window_ticks = static_cast<int>(in.ranged("the window", 1, 100'000'000));
  const auto meta_len = static_cast<std::size_t>(in.ranged("the description's length", 0, 1 << 24));
  const std::size_t meta_pos = in.pos();
  info.meta = nlohmann::json::parse(in.take(meta_len, "the description"), nullptr, false);
  if (info.meta.is_discarded() || !info.meta.is_object())
    in.fail_at(meta_pos, "the description is not a JSON object");
  g.name = info.meta.value("map", std::string());
  for (int i = 0; i < info.robots; ++i)
    info.homes.push_back(static_cast<Cell>(in.ranged("a home cell", -1, g.size() - 1, 1)));
  const auto items = in.ranged("the item count", 0, g.size());
  for (std::int64_t i = 0; i < items; ++i) {
    const std::size_t at = in.pos();
    const auto c = static_cast<Cell>(in.ranged("an item's cell", 0, g.size() - 1));
    const auto sku = static_cast<int>(in.ranged("an item's SKU", 0, info.skus - 1));
    if (g.kind(c) != CellKind::Storage && g.kind(c) != CellKind::Station)
      in.fail_at(at,
                 "an item lies on cell " + std::to_string(c) + ", not a storage or station cell");
    info.initial_items.emplace_back(c, sku);
  }
  in.checksum();
  return info;
}

}  // namespace

ReplayWriter::ReplayWriter(const ReplayInfo& info, bool compress)
    : compress_(compress),
      width_(info.grid.width),
      size_(info.grid.size()),
      robots_(info.robots),
      keyframe_interval_(info.keyframe_interval) {
  if (info.homes.size() != static_cast<std::size_t>(robots_) || keyframe_interval_ < 1)
    throw std::invalid_argument("replay: one home per robot and a positive keyframe interval");
  out_.append(kReplayMagic, 8);
  put_u32(out_, kReplayVersion);
  put_varint(out_, static_cast<std::uint64_t>(info.grid.height));
  put_varint(out_, static_cast<std::uint64_t>(info.grid.width));
  for (const CellKind k : info.grid.cells) out_.push_back(static_cast<char>(k));
  put_varint(out_, static_cast<std::uint64_t>(robots_));
  put_varint(out_, static_cast<std::uint64_t>(info.skus));
  put_varint(out_, static_cast<std::uint64_t>(keyframe_interval_));
  put_varint(out_, static_cast<std::uint64_t>(info.window_ticks));
  const std::string meta = info.meta.dump();
  put_varint(out_, meta.size());
  out_ += meta;
  for (const Cell h : info.homes) put_varint(out_, static_cast<std::uint64_t>(h + 1));
  put_varint(out_, info.initial_items.size());
  for (const auto& [c, sku] : info.initial_items) {
    put_varint(out_, static_cast<std::uint64_t>(c));
    put_varint(out_, static_cast<std::uint64_t>(sku));
  }
  checksum();
}

void ReplayWriter::checksum() {
  put_u32(out_, fnv1a(std::string_view(out_).substr(segment_start_)));
  segment_start_ = out_.size();
}

void ReplayWriter::add_frame(const std::vector<Cell>& cells, const std::vector<RobotPhase>& phases,
                             const std::vector<ReplayEvent>& events) {
  const auto n = static_cast<std::size_t>(robots_);
  if (finished_ || cells.size() != n || phases.size() != n)
    throw std::invalid_argument("replay: a frame needs one cell and one phase per robot");
  if (frames_ % keyframe_interval_ == 0) flush_segment();
  std::string& out = segment_;
  out.push_back(kFrameMarker);
  const std::size_t packed = out.size();
  out.append((n + 1) / 2, '\0');
  for (std::size_t i = 0; i < n; ++i) {
    const int move = frames_ == 0 ? 0 : move_code(previous_[i], cells[i], width_);
    if (move < 0 || cells[i] < 0 || cells[i] >= size_)
      throw std::invalid_argument("replay: robot " + std::to_string(i) + " jumps from cell " +
                                  std::to_string(previous_[i]) + " to " + std::to_string(cells[i]));
    const int code = static_cast<int>(phases[i]) * 5 + move;
    out[packed + i / 2] = static_cast<char>(out[packed + i / 2] | (code << (4 * (i % 2))));
  }
  put_varint(out, events.size());
  for (ReplayEvent e : events) {
    const auto type = static_cast<std::uint8_t>(e.type);
    out.push_back(static_cast<char>(type));
    for (int k = 0; k < 6; ++k)
      if (kEventFields[type] >> k & 1) put_varint(out, static_cast<std::uint64_t>(field(e, k) + 1));
  }
  // The first frame of a segment is its keyframe.
  if (frames_ % keyframe_interval_ == 0)
    for (const Cell c : cells) put_varint(out, static_cast<std::uint64_t>(c));
  previous_ = cells;
  ++frames_;
}

void ReplayWriter::flush_segment() {
  if (segment_.empty()) return;
  out_.push_back(kSegmentMarker);
  put_varint(out_, static_cast<std::uint64_t>(segment_first_));
  put_varint(out_, static_cast<std::uint64_t>(frames_ - segment_first_));
  std::string stored;
  if (compress_) {
    uLongf size = compressBound(segment_.size());
    stored.resize(size);
    if (compress2(reinterpret_cast<Bytef*>(stored.data()), &size,
                  reinterpret_cast<const Bytef*>(segment_.data()), segment_.size(),
                  Z_DEFAULT_COMPRESSION) != Z_OK)
      throw std::runtime_error("replay: zlib could not compress a segment");
    stored.resize(size);
  }
  out_.push_back(compress_ ? 1 : 0);
  put_varint(out_, segment_.size());
  const std::string& payload = compress_ ? stored : segment_;
  put_varint(out_, payload.size());
  out_ += payload;
  put_u32(out_, fnv1a(payload));
  segment_.clear();
  segment_first_ = frames_;
  segment_start_ = out_.size();
}

std::string ReplayWriter::finish() {
  if (!finished_) {
    flush_segment();
    out_.push_back(kTrailerMarker);
    put_varint(out_, static_cast<std::uint64_t>(frames_));
    checksum();
    finished_ = true;
  }
  return out_;
}

std::string encode_replay(const Replay& replay, bool compress) {
  ReplayWriter w(replay.info, compress);
  for (const ReplayFrame& f : replay.frames) w.add_frame(f.cells, f.phases, f.events);
  return w.finish();
}

namespace {

// The frames of one segment: `raw` holds `count` frame records from frame `first`, the first with
// its keyframe. `cells` carries the robots' cells from frame to frame.
void read_frames(Reader& in, const ReplayInfo& info, std::int64_t first, std::int64_t count,
                 std::vector<Cell>& cells, std::vector<ReplayFrame>& frames) {
  const Grid& g = info.grid;
  const auto n = static_cast<std::size_t>(info.robots);
  for (std::int64_t tick = first; tick < first + count; ++tick) {
    in.set_tick(tick);
    const std::uint8_t marker = in.byte("a frame marker");
    if (marker != kFrameMarker) {
      std::ostringstream hex;
      hex << std::hex << int{marker};
      in.fail_at(in.pos() - 1, "expected a frame ('F'), found byte 0x" + hex.str());
    }
    ReplayFrame frame;
    const std::size_t packed = in.pos();
    const std::string_view codes = in.take((n + 1) / 2, "the robots' moves");
    for (std::size_t i = 0; i < n; ++i) {
      const int code = (static_cast<std::uint8_t>(codes[i / 2]) >> (4 * (i % 2))) & 0xf;
      const std::size_t at = packed + i / 2;
      if (code > 14) in.fail_at(at, "robot " + std::to_string(i) + " has the invalid code 15");
      frame.phases.push_back(static_cast<RobotPhase>(code / 5));
      const int move = code % 5;
      if (tick == 0) {
        if (move != 0) in.fail_at(at, "robot " + std::to_string(i) + " moves in frame 0");
        continue;
      }
      const Cell c = cells[i];
      const int r = g.row(c), col = g.col(c);
      const int dr[] = {0, -1, 0, 1, 0}, dc[] = {0, 0, 1, 0, -1};
      const int nr = r + dr[move], nc = col + dc[move];
      if (nr < 0 || nr >= g.height || nc < 0 || nc >= g.width || !g.passable(g.at(nr, nc)))
        in.fail_at(at, "robot " + std::to_string(i) + " moves from (" + std::to_string(r) + "," +
                           std::to_string(col) + ") off the map or into an obstacle");
      cells[i] = g.at(nr, nc);
    }
    const auto events =
        in.ranged("the event count", 0, static_cast<std::int64_t>(in.size() - in.pos()));
    for (std::int64_t k = 0; k < events; ++k) {
      const std::size_t at = in.pos();
      const std::uint8_t type = in.byte("an event");
      if (type < 1 || type > kLastEventType)
        in.fail_at(at, "unknown event type " + std::to_string(type));
      ReplayEvent e;
      e.type = static_cast<ReplayEventType>(type);
      const std::int64_t size = g.size(), robots = info.robots, skus = info.skus;
      const std::int64_t lo[] = {0, -1, -1, -1, -1, 0};
      const std::int64_t hi[] = {robots - 1, INT32_MAX, size - 1, size - 1, skus - 1, INT32_MAX};
      static const char* const names[] = {"an event's robot", "an event's task",
                                          "an event's cell",  "an event's second cell",
                                          "an event's SKU",   "an event's value"};
      for (int f = 0; f < 6; ++f)
        if (kEventFields[type] >> f & 1)
          field(e, f) = static_cast<int>(in.ranged(names[f], lo[f], hi[f], 1));
      frame.events.push_back(e);
    }
    if (tick == first) {
      for (std::size_t i = 0; i < n; ++i) {
        const std::size_t at = in.pos();
        const auto c = static_cast<Cell>(in.ranged("a keyframe cell", 0, g.size() - 1));
        if (!g.passable(c)) in.fail_at(at, "robot " + std::to_string(i) + " stands on an obstacle");
        if (tick > 0 && c != cells[i])
          in.fail_at(at, "the keyframe puts robot " + std::to_string(i) + " on cell " +
                             std::to_string(c) + ", its moves on " + std::to_string(cells[i]));
        cells[i] = c;
      }
    }
    frame.cells = cells;
    frames.push_back(std::move(frame));
  }
  if (in.pos() != in.size()) in.fail("the segment holds bytes after its last frame");
}

}  // namespace

Replay decode_replay(std::string_view bytes, const std::string& name) {
  Reader in(bytes, name);
  Replay replay;
  replay.info = read_header(in, name);
  const ReplayInfo& info = replay.info;
  std::vector<Cell> cells(static_cast<std::size_t>(info.robots), kNoCell);
  for (std::int64_t tick = 0;;) {
    in.set_tick(tick);
    const std::size_t start = in.pos();
    const std::uint8_t marker = in.byte("a segment marker");
    if (marker == kTrailerMarker) {
      if (tick == 0) in.fail("the replay has no frames");
      const std::size_t at = in.pos();
      const auto count = static_cast<std::int64_t>(in.varint("the trailer"));
      if (count != tick)
        in.fail_at(at, "the trailer counts " + std::to_string(count) + " frames, the file holds " +
                           std::to_string(tick));
      in.checksum(start);
      if (in.pos() != in.size())
        in.fail(std::to_string(in.size() - in.pos()) + " bytes follow the trailer");
      return replay;
    }
    if (marker != kSegmentMarker) {
      std::ostringstream hex;
      hex << std::hex << int{marker};
      in.fail_at(start, "expected a segment ('S') or the trailer ('E'), found byte 0x" + hex.str());
    }
    const std::size_t at = in.pos();
    if (in.ranged("a segment's first frame", 0, INT64_MAX / 2) != tick)
      in.fail_at(at, "the segment does not start at frame " + std::to_string(tick));
    const auto count = in.ranged("a segment's frame count", 1, info.keyframe_interval);
    const std::uint8_t method = in.byte("a segment's method");
    if (method > 1) in.fail("unknown segment method " + std::to_string(method));
    const auto raw_size =
        static_cast<std::size_t>(in.ranged("a segment's size", 1, kMaxSegmentBytes));
    const auto stored_size =
        static_cast<std::size_t>(in.ranged("a segment's stored size", 0, kMaxSegmentBytes));
    const std::string_view payload = in.take(stored_size, "a segment");
    const std::size_t end = in.pos();
    if (in.u32("a segment's checksum") != fnv1a(payload))
      in.fail_at(start, "checksum mismatch: the segment of ticks " + std::to_string(tick) + " to " +
                            std::to_string(tick + count - 1) + " (bytes " + std::to_string(start) +
                            " to " + std::to_string(end) + ") is corrupted");
    std::string raw;
    if (method == 1) {
      raw.resize(raw_size);
      uLongf size = raw_size;
      if (uncompress(reinterpret_cast<Bytef*>(raw.data()), &size,
                     reinterpret_cast<const Bytef*>(payload.data()), payload.size()) != Z_OK ||
          size != raw_size)
        in.fail_at(start, "the segment of ticks " + std::to_string(tick) + " to " +
                              std::to_string(tick + count - 1) + " does not inflate to " +
                              std::to_string(raw_size) + " bytes");
    } else if (payload.size() != raw_size) {
      in.fail_at(start, "a stored segment's sizes differ");
    }
    const std::string segment_name = name + ": segment at byte " + std::to_string(start);
    Reader frames(method == 1 ? std::string_view(raw) : payload, segment_name);
    read_frames(frames, info, tick, count, cells, replay.frames);
    tick += count;
  }
}

std::string read_replay_bytes(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw_input_error(path, 0, "cannot open the replay file");
  if (fs::file_size(path, ec) > kMaxReplayBytes)
    throw_input_error(path, 0, "the replay file is larger than 1 GiB");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw_input_error(path, 0, "cannot open the replay file");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

Replay read_replay_file(const std::string& path) {
  return decode_replay(read_replay_bytes(path), path);
}

void write_replay_file(const std::string& path, const std::string& bytes) {
  write_file_atomic(path, bytes);
}

}  // namespace m2m
