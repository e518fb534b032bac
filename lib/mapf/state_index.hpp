#pragma once
// The node index of a space-time search (space_time_astar.hpp, focal_space_time_search.hpp): a
// map from a state key (cell and time, packed by the search) to the search's node id, cleared per
// search. A flat stamped array when the key space is small (cells x time layers of the 27x50 and
// most 61x100 searches), so that clearing costs nothing; open addressing (linear probing, grown
// at half load) otherwise. The flat array (stamp and value side by side) is anonymous memory
// that is never filled (the kernel's zero pages: stamp 0 is invalid), in 2 MB pages where the
// kernel allows (madvise): filling two vectors of 4 KB pages instead was 40% of `m2m plan`'s CPU
// time for ECBS on the kiva map, where a page fault costs microseconds on this virtual machine.
#include <cstdint>
#include <memory>
#include <vector>

namespace m2m {

class StateIndex {
 public:
  StateIndex();
  // Empties the index for keys in [0, key_space).
  void reset(std::uint64_t key_space);
  // The value slot of `key`, -1 when the key is new.
  int* slot(std::uint64_t key);

 private:
  std::vector<std::uint64_t> keys_;
  std::vector<int> values_;
  std::vector<std::size_t> used_slots_;
  struct FlatEntry {
    std::uint32_t stamp;  // the entry is valid when it equals stamp_
    int value;
  };
  struct Unmap {
    std::size_t bytes;
    void operator()(FlatEntry* p) const;
  };
  static std::unique_ptr<FlatEntry[], Unmap> map_zeroed(std::size_t entries);
  bool use_flat_ = false;
  std::size_t flat_size_ = 0;
  std::unique_ptr<FlatEntry[], Unmap> flat_;  // zero pages from mmap (stamp 0: invalid)
  std::uint32_t stamp_ = 0;
};

}  // namespace m2m
