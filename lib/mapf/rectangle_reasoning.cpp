#include "mapf/rectangle_reasoning.hpp"

#include <algorithm>
#include <cstdlib>

namespace m2m {

namespace {

// How far R may reach behind the conflict cell on each axis, and ahead of it (ahead it is also
// bounded by the robots' monotone runs through v). 8 and 16 cover the open areas of the kiva and
// restricted warehouses; the search over rectangles is at most 9 x 9 x 17 x 17 candidates.
constexpr int kBehind = 8;
constexpr int kAhead = 16;

// Local coordinates around the conflict cell: both robots move +i and +j; i runs along columns
// (sign sx), j along rows (sign sy).
struct Frame {
  const Grid& grid;
  int row0, col0, sx, sy;

  bool inside(int i, int j) const {
    const int r = row0 + sy * j, c = col0 + sx * i;
    return r >= 0 && r < grid.height && c >= 0 && c < grid.width;
  }
  Cell cell(int i, int j) const { return grid.at(row0 + sy * j, col0 + sx * i); }
  int i_of(Cell c) const { return (grid.col(c) - col0) * sx; }
  int j_of(Cell c) const { return (grid.row(c) - row0) * sy; }
  // The lowest i (or j) that stays on the grid, no further back than kBehind.
  int lowest_i() const { return std::max(-kBehind, sx > 0 ? -col0 : col0 - (grid.width - 1)); }
  int lowest_j() const { return std::max(-kBehind, sy > 0 ? -row0 : row0 - (grid.height - 1)); }
};

// Walks `path` on from time t while it moves +i or +j (no waits, never beyond kAhead) and
// returns, for k = 0, 1, ... along `axis` (0: i, 1: j), the other coordinate where the path first
// reaches k: for the robot crossing upwards (axis j) the column where it first reaches each row.
std::vector<int> monotone_run(const Frame& f, const Path& path, int t, int axis) {
  std::vector<int> first{0};
  int at[2] = {0, 0};
  for (auto s = static_cast<std::size_t>(t) + 1; s < path.size(); ++s) {
    const int di = f.i_of(path[s]) - f.i_of(path[s - 1]);
    const int dj = f.j_of(path[s]) - f.j_of(path[s - 1]);
    if (!((di == 1 && dj == 0) || (di == 0 && dj == 1))) break;
    at[0] += di;
    at[1] += dj;
    if (at[0] > kAhead || at[1] > kAhead) break;
    if ((axis == 0 ? di : dj) == 1) first.push_back(at[1 - axis]);
  }
  return first;
}

// The cells of the window [ilo - 1, ihi + 1] x [jlo - 1, jhi + 1] (one cell of margin for the
// neighbours outside R): each robot's distance from its start (-1 off the grid or on obstacles)
// and a prefix sum of the cells that break check (a).
class Window {
 public:
  Window(const Frame& f, const DistanceTable& dist, Cell start_p, Cell start_q, int t, int ilo,
         int ihi, int jlo, int jhi)
      : ilo_(ilo), jlo_(jlo), ni_(ihi - ilo + 3), nj_(jhi - jlo + 3), t_(t) {
    const auto n = static_cast<std::size_t>(ni_ * nj_);
    dp_.assign(n, -1);
    dq_.assign(n, -1);
    bad_.assign(static_cast<std::size_t>((ni_ + 1) * (nj_ + 1)), 0);
    for (int j = jlo - 1; j <= jhi + 1; ++j)
      for (int i = ilo - 1; i <= ihi + 1; ++i) {
        if (!f.inside(i, j) || !f.grid.passable(f.cell(i, j))) continue;
        const Cell c = f.cell(i, j);
        dp_[index(i, j)] = dist(c, start_p);
        dq_[index(i, j)] = dist(c, start_q);
      }
    // bad_ is a summed-area table over the window's own index (x, y), one row and column of 0s.
    for (int y = 0; y < nj_; ++y)
      for (int x = 0; x < ni_; ++x) {
        const int i = x + ilo_ - 1, j = y + jlo_ - 1;
        const std::size_t k = index(i, j);
        const bool b = dp_[k] >= 0 && (dp_[k] != tau(i, j) || dq_[k] != tau(i, j));
        bad_[sum_index(x + 1, y + 1)] = (b ? 1 : 0) + bad_[sum_index(x, y + 1)] +
                                        bad_[sum_index(x + 1, y)] - bad_[sum_index(x, y)];
      }
  }

  int tau(int i, int j) const { return t_ + i + j; }
  bool passable(int i, int j) const { return dp_[index(i, j)] >= 0; }
  int dp(int i, int j) const { return dp_[index(i, j)]; }
  int dq(int i, int j) const { return dq_[index(i, j)]; }
  // Whether some passable cell of [i0, i1] x [j0, j1] breaks check (a).
  bool any_bad(int i0, int i1, int j0, int j1) const {
    const int x0 = i0 - ilo_ + 1, x1 = i1 - ilo_ + 2, y0 = j0 - jlo_ + 1, y1 = j1 - jlo_ + 2;
    return bad_[sum_index(x1, y1)] - bad_[sum_index(x0, y1)] - bad_[sum_index(x1, y0)] +
               bad_[sum_index(x0, y0)] >
           0;
  }

 private:
  std::size_t index(int i, int j) const {
    return static_cast<std::size_t>((j - jlo_ + 1) * ni_ + (i - ilo_ + 1));
  }
  std::size_t sum_index(int x, int y) const { return static_cast<std::size_t>(y * (ni_ + 1) + x); }

  int ilo_, jlo_, ni_, nj_, t_;
  std::vector<int> dp_, dq_, bad_;
};

// Check (b) of the header for R = [i0, i1] x [j0, j1]: the robot crossing upwards (distances
// dp) enters only through row j0, the one crossing rightwards (dq) only through column i0. An
// entry into a cell e of R from its neighbour o outside needs D(o) = D(e) - 1 = tau(e) - 1, which
// is tau(o) for a neighbour on the left or below and tau(o) - 2 for one on the right or above.
bool entries_ok(const Window& w, int i0, int i1, int j0, int j1) {
  const auto enters = [&](bool upwards, int ei, int ej, int oi, int oj) {
    if (!w.passable(ei, ej) || !w.passable(oi, oj)) return false;
    const int d = upwards ? w.dp(oi, oj) : w.dq(oi, oj);
    return d == w.tau(ei, ej) - 1;
  };
  for (int j = j0 + 1; j <= j1; ++j)
    if (enters(true, i0, j, i0 - 1, j) || enters(true, i1, j, i1 + 1, j)) return false;
  if (j1 > j0)
    for (int i = i0; i <= i1; ++i)
      if (enters(true, i, j1, i, j1 + 1)) return false;
  for (int i = i0 + 1; i <= i1; ++i)
    if (enters(false, i, j0, i, j0 - 1) || enters(false, i, j1, i, j1 + 1)) return false;
  if (i1 > i0)
    for (int j = j0; j <= j1; ++j)
      if (enters(false, i1, j, i1 + 1, j)) return false;
  return true;
}

struct Rectangle {
  int i0 = 0, i1 = 0, j0 = 0, j1 = 0;
  int area() const { return (i1 - i0 + 1) * (j1 - j0 + 1); }
};

// The largest rectangle for robot P crossing upwards and Q rightwards that passes the checks of
// the header and whose far sides the current paths reach on time; area 1 (the conflict cell
// alone, a plain vertex split) when there is none.
Rectangle largest_rectangle(const Frame& f, const DistanceTable& dist, Cell start_p, const Path& pp,
                            Cell start_q, const Path& pq, int t) {
  const std::vector<int> p_col = monotone_run(f, pp, t, 1);  // P's column on each row ahead
  const std::vector<int> q_row = monotone_run(f, pq, t, 0);  // Q's row on each column ahead
  const int jhi = static_cast<int>(p_col.size()) - 1, ihi = static_cast<int>(q_row.size()) - 1;
  const int ilo = f.lowest_i(), jlo = f.lowest_j();
  const Window w(f, dist, start_p, start_q, t, ilo, ihi, jlo, jhi);
  // Where the starts lie in the frame: a start inside R must be on P's entry row or Q's entry
  // column (check (b)).
  const int pi = f.i_of(start_p), pj = f.j_of(start_p);
  const int qi = f.i_of(start_q), qj = f.j_of(start_q);
  Rectangle best;
  for (int j1 = jhi; j1 >= 0; --j1)
    for (int i1 = ihi; i1 >= p_col[static_cast<std::size_t>(j1)]; --i1) {
      if (q_row[static_cast<std::size_t>(i1)] > j1) continue;  // Q reaches column i1 above R
      for (int i0 = ilo; i0 <= 0; ++i0)
        for (int j0 = jlo; j0 <= 0; ++j0) {
          const Rectangle r{i0, i1, j0, j1};
          if (r.area() <= best.area()) break;  // smaller still as j0 grows
          if (w.any_bad(i0, i1, j0, j1)) continue;
          const auto in = [&](int i, int j) { return i >= i0 && i <= i1 && j >= j0 && j <= j1; };
          if ((in(pi, pj) && pj > j0) || (in(qi, qj) && qi > i0)) continue;
          if (!entries_ok(w, i0, i1, j0, j1)) continue;
          best = r;
          break;
        }
    }
  return best;
}

}  // namespace

void append_barrier_cells(const Grid& grid, const BarrierConstraint& barrier,
                          std::vector<std::pair<Cell, int>>& out) {
  const int r0 = grid.row(barrier.first), c0 = grid.col(barrier.first);
  const int r1 = grid.row(barrier.last), c1 = grid.col(barrier.last);
  const int dr = (r1 > r0) - (r1 < r0), dc = (c1 > c0) - (c1 < c0);
  const int n = std::max(std::abs(r1 - r0), std::abs(c1 - c0));
  for (int k = 0; k <= n; ++k) {
    const Cell c = grid.at(r0 + k * dr, c0 + k * dc);
    if (grid.passable(c)) out.emplace_back(c, barrier.t + k);
  }
}

RectangleReasoning::RectangleReasoning(const Grid& grid, const DistanceTable& dist)
    : grid_(grid), dist_(dist) {}

std::optional<std::pair<BarrierConstraint, BarrierConstraint>> RectangleReasoning::split(
    int a, Cell sa, const Path& pa, int b, Cell sb, const Path& pb, Cell v, int t) const {
  const auto ut = static_cast<std::size_t>(t);
  if (t < 1 || ut >= pa.size() || ut >= pb.size() || pa[ut] != v || pb[ut] != v)
    return std::nullopt;
  // Both robots on a shortest path from their start at the conflict (so neither waited).
  if (dist_(v, sa) != t || dist_(v, sb) != t) return std::nullopt;
  // One robot came in along a row (moving in i), the other along a column (in j).
  const Cell from_a = pa[ut - 1], from_b = pb[ut - 1];
  const bool a_in_i = grid_.row(from_a) == grid_.row(v);
  const bool b_in_i = grid_.row(from_b) == grid_.row(v);
  if (a_in_i == b_in_i) return std::nullopt;
  const Cell from_i = a_in_i ? from_a : from_b, from_j = a_in_i ? from_b : from_a;
  const Frame f{grid_, grid_.row(v), grid_.col(v), grid_.col(v) - grid_.col(from_i),
                grid_.row(v) - grid_.row(from_j)};
  // Either robot may be the one crossing upwards; the larger rectangle wins.
  const Rectangle a_up = largest_rectangle(f, dist_, sa, pa, sb, pb, t);
  const Rectangle b_up = largest_rectangle(f, dist_, sb, pb, sa, pa, t);
  const bool up_is_a = a_up.area() >= b_up.area();
  const Rectangle& r = up_is_a ? a_up : b_up;
  if (r.area() < 2) return std::nullopt;
  const BarrierConstraint top{up_is_a ? a : b, f.cell(r.i0, r.j1), f.cell(r.i1, r.j1),
                              t + r.i0 + r.j1};
  const BarrierConstraint right{up_is_a ? b : a, f.cell(r.i1, r.j0), f.cell(r.i1, r.j1),
                                t + r.i1 + r.j0};
  return std::pair{top, right};
}

}  // namespace m2m
