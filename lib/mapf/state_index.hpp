#pragma once
// The node index of a space-time search (space_time_astar.hpp, focal_space_time_search.hpp): a
// map from a state key (cell and time, packed by the search) to the search's node id, cleared per
// search. A flat stamped array when the key space is small (cells x time layers of the 27x50 and
// most 61x100 searches), so that clearing costs nothing; open addressing (linear probing, grown
// at half load) otherwise.
#include <cstdint>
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
  bool flat_ = false;
  std::vector<int> flat_values_;
  std::vector<std::uint32_t> flat_stamps_;
  std::uint32_t stamp_ = 0;
};

}  // namespace m2m
