#include "warehouse/sku_index.hpp"

#include <array>
#include <stdexcept>
#include <string>

// nanoflann's header trips -Wmaybe-uninitialized under g++ 12 -O3 (DESIGN.md §5); -isystem does
// not help for /usr/include, so silence it around the include.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <nanoflann.hpp>
#pragma GCC diagnostic pop

namespace m2m {

namespace {

// nanoflann dataset adaptor: points are (row, col) pairs.
struct Points {
  std::vector<std::array<double, 2>> xy;
  std::size_t kdtree_get_point_count() const { return xy.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return xy[i][d]; }
  template <class Box>
  bool kdtree_get_bbox(Box&) const {
    return false;
  }
};

using Metric = nanoflann::L1_Adaptor<double, Points, double>;
using DynamicTree = nanoflann::KDTreeSingleIndexDynamicAdaptor<Metric, Points, 2>;
using StaticTree = nanoflann::KDTreeSingleIndexAdaptor<Metric, Points, 2>;

// The forest of the dynamic adaptor has log2(max points) + 1 trees, every query visits all of
// them: bound it by the grid size rather than nanoflann's default of 10^9 points.
constexpr std::size_t kLeafSize = 8;

}  // namespace

struct SkuIndex::Impl {
  struct PerSku {
    // Dynamic: append-only points (removed ones stay, lazily deleted in the tree).
    // Rebuild: exactly the live points.
    Points points;
    std::vector<Cell> cells;  // cell of each point
    std::unique_ptr<DynamicTree> dynamic;
    std::unique_ptr<StaticTree> fixed;
    bool dirty = true;
    int live = 0;
  };

  const Grid* grid;
  SkuIndexMode mode;
  std::vector<PerSku> skus;
  std::vector<std::int32_t> point_of;  // cell -> point index in its SKU, -1 if none
  std::vector<std::int32_t> sku_of;    // cell -> indexed SKU, kNoSku if none

  std::size_t max_points() const { return static_cast<std::size_t>(grid->size()) + 1; }

  void reset_sku(PerSku& s) const {
    s.points.xy.clear();
    s.cells.clear();
    s.live = 0;
    s.fixed.reset();
    s.dirty = true;
    s.dynamic.reset();
    if (mode == SkuIndexMode::Dynamic)
      s.dynamic = std::make_unique<DynamicTree>(
          2, s.points, nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize), max_points());
  }

  PerSku& at(int sku, const char* what) {
    if (sku < 0 || sku >= static_cast<int>(skus.size()))
      throw std::logic_error(std::string("SkuIndex::") + what + ": SKU " + std::to_string(sku) +
                             " out of range");
    return skus[static_cast<std::size_t>(sku)];
  }
};

SkuIndex::SkuIndex(const Grid& grid, int num_skus, SkuIndexMode mode)
    : impl_(std::make_unique<Impl>()) {
  impl_->grid = &grid;
  impl_->mode = mode;
  impl_->skus.resize(static_cast<std::size_t>(num_skus));
  for (auto& s : impl_->skus) impl_->reset_sku(s);
  impl_->point_of.assign(static_cast<std::size_t>(grid.size()), -1);
  impl_->sku_of.assign(static_cast<std::size_t>(grid.size()), kNoSku);
}

SkuIndex::~SkuIndex() = default;
SkuIndex::SkuIndex(SkuIndex&&) noexcept = default;
SkuIndex& SkuIndex::operator=(SkuIndex&&) noexcept = default;

void SkuIndex::rebuild(const Inventory& inventory) {
  Impl& m = *impl_;
  for (auto& s : m.skus) m.reset_sku(s);
  std::fill(m.point_of.begin(), m.point_of.end(), -1);
  std::fill(m.sku_of.begin(), m.sku_of.end(), kNoSku);
  for (int k = 0; k < inventory.num_skus() && k < static_cast<int>(m.skus.size()); ++k) {
    Impl::PerSku& s = m.skus[static_cast<std::size_t>(k)];
    for (const Cell c : inventory.storage_with(k)) {
      m.point_of[static_cast<std::size_t>(c)] = static_cast<std::int32_t>(s.cells.size());
      m.sku_of[static_cast<std::size_t>(c)] = k;
      s.cells.push_back(c);
      s.points.xy.push_back({double(m.grid->row(c)), double(m.grid->col(c))});
    }
    s.live = static_cast<int>(s.cells.size());
    if (s.dynamic && !s.cells.empty())
      s.dynamic->addPoints(0, static_cast<std::uint32_t>(s.cells.size() - 1));
  }
}

void SkuIndex::add(Cell c, int sku) {
  Impl& m = *impl_;
  Impl::PerSku& s = m.at(sku, "add");
  const auto ci = static_cast<std::size_t>(c);
  if (m.sku_of[ci] != kNoSku)
    throw std::logic_error("SkuIndex::add: cell " + std::to_string(c) + " already holds SKU " +
                           std::to_string(m.sku_of[ci]));
  const auto index = static_cast<std::uint32_t>(s.cells.size());
  m.point_of[ci] = static_cast<std::int32_t>(index);
  m.sku_of[ci] = sku;
  s.cells.push_back(c);
  s.points.xy.push_back({double(m.grid->row(c)), double(m.grid->col(c))});
  ++s.live;
  if (s.dynamic) {
    // Removed points stay in the dynamic dataset; start afresh once they dominate it.
    if (s.points.xy.size() >= m.max_points() / 2) {
      std::vector<Cell> keep;
      for (std::size_t i = 0; i < s.cells.size(); ++i) {
        const auto x = static_cast<std::size_t>(s.cells[i]);
        if (m.sku_of[x] == sku && m.point_of[x] == static_cast<std::int32_t>(i))
          keep.push_back(s.cells[i]);
      }
      m.reset_sku(s);
      for (const Cell x : keep) {
        m.point_of[static_cast<std::size_t>(x)] = static_cast<std::int32_t>(s.cells.size());
        s.cells.push_back(x);
        s.points.xy.push_back({double(m.grid->row(x)), double(m.grid->col(x))});
      }
      s.live = static_cast<int>(keep.size());
      if (!keep.empty()) s.dynamic->addPoints(0, static_cast<std::uint32_t>(keep.size() - 1));
    } else {
      s.dynamic->addPoints(index, index);
    }
  } else {
    s.dirty = true;
  }
}

void SkuIndex::remove(Cell c, int sku) {
  Impl& m = *impl_;
  Impl::PerSku& s = m.at(sku, "remove");
  const auto ci = static_cast<std::size_t>(c);
  if (m.sku_of[ci] != sku)
    throw std::logic_error("SkuIndex::remove: cell " + std::to_string(c) + " holds no SKU " +
                           std::to_string(sku));
  const auto index = static_cast<std::size_t>(m.point_of[ci]);
  m.point_of[ci] = -1;
  m.sku_of[ci] = kNoSku;
  --s.live;
  if (s.dynamic) {
    s.dynamic->removePoint(index);
  } else {
    // Swap with the last point; the tree is rebuilt on the next query.
    const Cell last = s.cells.back();
    s.cells[index] = last;
    s.points.xy[index] = s.points.xy.back();
    if (last != c) m.point_of[static_cast<std::size_t>(last)] = static_cast<std::int32_t>(index);
    s.cells.pop_back();
    s.points.xy.pop_back();
    s.dirty = true;
  }
}

int SkuIndex::count(int sku) const {
  if (sku < 0 || sku >= static_cast<int>(impl_->skus.size())) return 0;
  return impl_->skus[static_cast<std::size_t>(sku)].live;
}

int SkuIndex::kth_nearest_distance(Cell c, int sku, int k) const {
  if (k < 1 || count(sku) < k) return -1;
  Impl& m = *impl_;
  Impl::PerSku& s = m.skus[static_cast<std::size_t>(sku)];
  const double query[2] = {double(m.grid->row(c)), double(m.grid->col(c))};
  std::vector<std::size_t> index(static_cast<std::size_t>(k));
  std::vector<double> dist(static_cast<std::size_t>(k));
  nanoflann::KNNResultSet<double, std::size_t> result(static_cast<std::size_t>(k));
  result.init(index.data(), dist.data());
  if (s.dynamic) {
    s.dynamic->findNeighbors(result, query, nanoflann::SearchParams());
  } else {
    if (s.dirty || !s.fixed) {
      s.fixed = std::make_unique<StaticTree>(2, s.points,
                                             nanoflann::KDTreeSingleIndexAdaptorParams(kLeafSize));
      s.fixed->buildIndex();
      s.dirty = false;
    }
    s.fixed->findNeighbors(result, query, nanoflann::SearchParams());
  }
  return static_cast<int>(dist[static_cast<std::size_t>(k - 1)] + 0.5);
}

}  // namespace m2m
