#include "mapf/state_index.hpp"

#include <sys/mman.h>

#include <algorithm>
#include <new>

namespace m2m {

namespace {

constexpr std::uint64_t kEmptyKey = ~std::uint64_t{0};

std::uint64_t mix(std::uint64_t x) {
  x ^= x >> 33;
  x *= 0xff51afd7ed558ccdULL;
  x ^= x >> 33;
  return x;
}

constexpr std::size_t kHugePage = std::size_t{2} << 20;

}  // namespace

void StateIndex::Unmap::operator()(FlatEntry* p) const {
  if (p) munmap(p, bytes);
}

std::unique_ptr<StateIndex::FlatEntry[], StateIndex::Unmap> StateIndex::map_zeroed(
    std::size_t entries) {
  const std::size_t bytes = (entries * sizeof(FlatEntry) + kHugePage - 1) / kHugePage * kHugePage;
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  madvise(p, bytes, MADV_HUGEPAGE);  // a hint: 4 KB pages if the kernel declines
  return std::unique_ptr<FlatEntry[], Unmap>(static_cast<FlatEntry*>(p), Unmap{bytes});
}

StateIndex::StateIndex() : keys_(1024, kEmptyKey), values_(1024, -1) {}

void StateIndex::reset(std::uint64_t key_space) {
  constexpr std::uint64_t kMaxFlat = std::uint64_t{1} << 22;
  use_flat_ = key_space <= kMaxFlat;
  if (use_flat_) {
    if (flat_size_ < key_space) {
      const std::size_t size = std::max<std::size_t>(key_space, 2 * flat_size_);
      flat_ = map_zeroed(size);
      flat_size_ = size;
      stamp_ = 0;
    }
    if (++stamp_ == 0) {  // wrapped: clear once
      std::fill(flat_.get(), flat_.get() + flat_size_, FlatEntry{0, 0});
      stamp_ = 1;
    }
    return;
  }
  for (const std::size_t s : used_slots_) keys_[s] = kEmptyKey;
  used_slots_.clear();
}

int* StateIndex::slot(std::uint64_t key) {
  if (use_flat_) {
    FlatEntry& e = flat_[static_cast<std::size_t>(key)];
    if (e.stamp != stamp_) {
      e.stamp = stamp_;
      e.value = -1;
    }
    return &e.value;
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
