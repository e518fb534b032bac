#include "mapf/vertex_cover.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <tuple>
#include <utility>

namespace m2m {

namespace {

// One connected component: weights[u][v] (0: no edge), vertices 0 .. m-1.
class ComponentCover {
 public:
  ComponentCover(std::vector<std::vector<int>> weights, std::int64_t budget)
      : w_(std::move(weights)),
        m_(static_cast<int>(w_.size())),
        budget_(budget),
        x_(static_cast<std::size_t>(m_), 0),
        assigned_(static_cast<std::size_t>(m_), false),
        need_(static_cast<std::size_t>(m_), 0) {
    for (int v = 0; v < m_; ++v) order_.push_back(v);
    const auto degree = [&](int v) {
      return std::count_if(w_[static_cast<std::size_t>(v)].begin(),
                           w_[static_cast<std::size_t>(v)].end(), [](int x) { return x > 0; });
    };
    std::stable_sort(order_.begin(), order_.end(),
                     [&](int a, int b) { return degree(a) > degree(b); });
  }

  VertexCover solve() {
    search(0, 0);
    if (aborted_ || best_ == std::numeric_limits<long long>::max())
      return {rest_bound(), false};  // nothing assigned yet: the root's lower bound
    return {best_, true};
  }

 private:
  int weight(int u, int v) const {
    return w_[static_cast<std::size_t>(u)][static_cast<std::size_t>(v)];
  }

  // A lower bound on what the unassigned vertices must still add: each pays at least what its
  // edges to assigned vertices leave uncovered (need_), and on top of that any cover pays, on
  // each of a set of vertex-disjoint edges between unassigned vertices, the weight those needs
  // leave (greedy, heaviest first). Fills need_.
  long long rest_bound() {
    long long bound = 0;
    for (int u = 0; u < m_; ++u) {
      const auto uu = static_cast<std::size_t>(u);
      if (assigned_[uu]) continue;
      int need = 0;
      for (int a = 0; a < m_; ++a)
        if (assigned_[static_cast<std::size_t>(a)])
          need = std::max(need, weight(u, a) - x_[static_cast<std::size_t>(a)]);
      need_[uu] = need;
      bound += need;
    }
    std::vector<std::tuple<int, int, int>> residual;  // (weight left, u, v)
    for (int u = 0; u < m_; ++u)
      for (int v = u + 1; v < m_; ++v) {
        if (assigned_[static_cast<std::size_t>(u)] || assigned_[static_cast<std::size_t>(v)])
          continue;
        const int left =
            weight(u, v) - need_[static_cast<std::size_t>(u)] - need_[static_cast<std::size_t>(v)];
        if (left > 0) residual.emplace_back(left, u, v);
      }
    std::sort(residual.begin(), residual.end(), std::greater<>());
    std::vector<bool> used(static_cast<std::size_t>(m_), false);
    for (const auto& [left, u, v] : residual) {
      if (used[static_cast<std::size_t>(u)] || used[static_cast<std::size_t>(v)]) continue;
      used[static_cast<std::size_t>(u)] = used[static_cast<std::size_t>(v)] = true;
      bound += left;
    }
    return bound;
  }

  void search(int k, long long sum) {
    if (aborted_) return;
    if (++nodes_ > budget_) {
      aborted_ = true;
      return;
    }
    if (k == m_) {
      best_ = std::min(best_, sum);
      return;
    }
    if (sum + rest_bound() >= best_) return;
    const int v = order_[static_cast<std::size_t>(k)];
    const auto uv = static_cast<std::size_t>(v);
    const int lo = need_[uv];
    int hi = lo;
    for (int u = 0; u < m_; ++u)
      if (!assigned_[static_cast<std::size_t>(u)] && u != v) hi = std::max(hi, weight(v, u));
    assigned_[uv] = true;
    for (int value = lo; value <= hi && !aborted_; ++value) {
      x_[uv] = value;
      search(k + 1, sum + value);
    }
    assigned_[uv] = false;
    x_[uv] = 0;
  }

  std::vector<std::vector<int>> w_;
  int m_;
  std::int64_t budget_, nodes_ = 0;
  std::vector<int> order_, x_;
  std::vector<bool> assigned_;
  std::vector<int> need_;
  long long best_ = std::numeric_limits<long long>::max();
  bool aborted_ = false;
};

}  // namespace

VertexCover min_weighted_vertex_cover(int n, const std::vector<WeightedEdge>& edges,
                                      std::int64_t node_budget) {
  std::vector<std::vector<std::pair<int, int>>> adjacent(static_cast<std::size_t>(n));
  for (const WeightedEdge& e : edges)
    if (e.weight > 0 && e.u != e.v) {
      adjacent[static_cast<std::size_t>(e.u)].emplace_back(e.v, e.weight);
      adjacent[static_cast<std::size_t>(e.v)].emplace_back(e.u, e.weight);
    }
  VertexCover total;
  std::vector<int> component(static_cast<std::size_t>(n), -1);
  for (int s = 0; s < n; ++s) {
    if (component[static_cast<std::size_t>(s)] >= 0 ||
        adjacent[static_cast<std::size_t>(s)].empty())
      continue;
    // Collect the component of s (breadth first), numbering its vertices 0 .. m-1.
    std::vector<int> members{s};
    component[static_cast<std::size_t>(s)] = 0;
    for (std::size_t q = 0; q < members.size(); ++q)
      for (const auto& [v, weight] : adjacent[static_cast<std::size_t>(members[q])])
        if (component[static_cast<std::size_t>(v)] < 0) {
          component[static_cast<std::size_t>(v)] = static_cast<int>(members.size());
          members.push_back(v);
        }
    const std::size_t m = members.size();
    std::vector<std::vector<int>> weights(m, std::vector<int>(m, 0));
    for (std::size_t a = 0; a < m; ++a)
      for (const auto& [v, weight] : adjacent[static_cast<std::size_t>(members[a])]) {
        const auto b = static_cast<std::size_t>(component[static_cast<std::size_t>(v)]);
        weights[a][b] = std::max(weights[a][b], weight);
      }
    if (m == 2) {  // one edge: its weight
      total.value += weights[0][1];
      continue;
    }
    const VertexCover part = ComponentCover(std::move(weights), node_budget).solve();
    total.value += part.value;
    total.exact = total.exact && part.exact;
  }
  return total;
}

}  // namespace m2m
