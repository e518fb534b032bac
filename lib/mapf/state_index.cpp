#include "mapf/state_index.hpp"

#include <algorithm>

namespace m2m {

namespace {

constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};

std::uint64_t mix(std::uint64_t x) {
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  return x;
}

}  // namespace

StateIndex::StateIndex() : keys_(1024, kEmptyKey), values_(1024, -1) {}

void StateIndex::reset(std::uint64_t key_space) {
  constexpr std::uint64_t kMaxFlat = std::uint64_t{1} << 22;
  flat_ = key_space <= kMaxFlat;
  if (flat_) {
    if (flat_stamps_.size() < key_space) {
      const std::size_t size = std::max<std::size_t>(key_space, 2 * flat_stamps_.size());
      flat_stamps_.assign(size, 0);
      flat_values_.assign(size, -1);
      stamp_ = 0;
    }
    if (++stamp_ == 0) {  // wrapped: clear once
      std::fill(flat_stamps_.begin(), flat_stamps_.end(), 0);
      stamp_ = 1;
    }
    return;
  }
  for (const std::size_t s : used_slots_) keys_[s] = kEmptyKey;
  used_slots_.clear();
}

int* StateIndex::slot(std::uint64_t key) {
  if (flat_) {
    const auto k = static_cast<std::size_t>(key);
    if (flat_stamps_[k] != stamp_) {
      flat_stamps_[k] = stamp_;
      flat_values_[k] = -1;
    }
    return &flat_values_[k];
  }
  if (used_slots_.size() * 2 >= keys_.size()) {
    // Grow and rehash.
    std::vector<std::uint64_t> old_keys(keys_.size() * 2, kEmptyKey);
    std::vector<int> old_values(values_.size() * 2, -1);
    old_keys.swap(keys_);
    old_values.swap(values_);
    std::vector<std::size_t> old_used;
    old_used.swap(used_slots_);
    const std::size_t mask = keys_.size() - 1;
    for (const std::size_t s : old_used) {
      std::size_t i = mix(old_keys[s]) & mask;
      while (keys_[i] != kEmptyKey) i = (i + 1) & mask;
      keys_[i] = old_keys[s];
      values_[i] = old_values[s];
      used_slots_.push_back(i);
    }
  }
  const std::size_t mask = keys_.size() - 1;
  std::size_t i = mix(key) & mask;
  while (keys_[i] != kEmptyKey && keys_[i] != key) i = (i + 1) & mask;
  if (keys_[i] == kEmptyKey) {
    keys_[i] = key;
    values_[i] = -1;
    used_slots_.push_back(i);
  }
  return &values_[i];
}

}  // namespace m2m
