// The group search (group_search.hpp).
#include "group_search.hpp"

#include "memo_table.hpp"

#include <algorithm>
#include <bit>
#include <optional>

namespace mrta::allocation {

namespace {

constexpr std::size_t kBetterKept = 16;  // improving packings reported, the last ones

class GroupSearch {
 public:
  GroupSearch(const ColumnPool& pool, const std::vector<int>& agents, const std::vector<double>& value)
      : pool_(pool), v_(value), used_(static_cast<std::size_t>(pool.words), 0), key_(used_.size()) {
    for (int a : agents) {
      std::vector<int> list;
      for (int c : pool.by_agent[static_cast<std::size_t>(a)]) {
        if (value[static_cast<std::size_t>(c)] > 0.0) list.push_back(c);
      }
      std::stable_sort(list.begin(), list.end(), [&](int x, int y) {
        return value[static_cast<std::size_t>(x)] > value[static_cast<std::size_t>(y)];
      });
      if (!list.empty()) lists_.push_back(std::move(list));
    }
    std::stable_sort(lists_.begin(), lists_.end(), [](const auto& x, const auto& y) { return x.size() < y.size(); });
    const std::size_t n = lists_.size();
    if (n >= 3) memo_.emplace(pool.words);  // levels 1 .. n-2 use it
    top_.assign(n, -1);
    top_value_.assign(n, 0.0);
    next_value_.assign(n, 0.0);
    paired_.assign(n, 0);
    reach_.assign(n + 1, std::vector<std::uint64_t>(used_.size(), 0));
    for (std::size_t k = n; k-- > 0;) {
      reach_[k] = reach_[k + 1];
      for (int c : lists_[k]) {
        const std::uint64_t* mask = pool.mask(c);
        for (std::size_t w = 0; w < used_.size(); ++w) reach_[k][w] |= mask[w];
      }
    }
    // The rows the group can take, numbered densely, and per agent and row the columns of its
    // list that hold the row, as bits.
    local_.assign(static_cast<std::size_t>(pool.tasks), -1);
    int rows = 0;
    for (int t = 0; t < pool.tasks; ++t)
      if ((reach_[0][static_cast<std::size_t>(t) >> 6] >> (t & 63)) & 1u) local_[static_cast<std::size_t>(t)] = rows++;
    offset_.assign(n + 1, 0);
    for (std::size_t k = 0; k < n; ++k) offset_[k + 1] = offset_[k] + (lists_[k].size() + 63) / 64;
    holding_.assign(static_cast<std::size_t>(rows), {});
    for (std::size_t k = 0; k < n; ++k) {
      for (std::size_t i = 0; i < lists_[k].size(); ++i) {
        for (int t : pool.tasks_of(lists_[k][i])) {
          auto& bits = holding_[static_cast<std::size_t>(local_[static_cast<std::size_t>(t)])];
          if (bits.empty()) bits.assign(offset_[n], 0);
          bits[offset_[k] + i / 64] |= std::uint64_t{1} << (i % 64);
        }
      }
    }
    blocked_.assign((n + 1) * offset_[n], 0);
  }

  GroupSearchResult run(const std::vector<int>& start, std::int64_t cap, const std::function<bool()>& out_of_time) {
    out_of_time_ = &out_of_time;
    GroupSearchResult out;
    for (const auto& list : lists_) out.upper += v_[static_cast<std::size_t>(list.front())];
    for (int c : start) {
      if (v_[static_cast<std::size_t>(c)] > 0.0) {
        best_ += v_[static_cast<std::size_t>(c)];
        best_packing_.push_back(c);
      }
    }
    cap_ = cap;
    dfs(0, 0.0);
    out.best = best_;
    out.packing = best_packing_;
    out.nodes = std::min(nodes_, cap_);  // the node that found the cap spent is not searched
    out.complete = !stopped_;
    if (out.complete) out.upper = best_;
    out.better = std::move(better_);
    return out;
  }

 private:
  void flip(int c) {
    const std::uint64_t* mask = pool_.mask(c);
    for (std::size_t w = 0; w < used_.size(); ++w) used_[w] ^= mask[w];
  }
  void set_key(std::size_t level) {
    for (std::size_t w = 0; w < used_.size(); ++w) key_[w] = used_[w] & reach_[level][w];
  }
  void improve(double value, const std::vector<int>& packing) {
    best_ = value;
    best_packing_ = packing;
    if (better_.size() == kBetterKept) better_.erase(better_.begin());
    better_.push_back(packing);
  }

  void dfs(std::size_t level, double gained) {
    if (stopped_) return;
    if (++nodes_ > cap_ || ((nodes_ & 1023) == 0 && (*out_of_time_)())) {
      stopped_ = true;
      return;
    }
    if (level == lists_.size()) {
      if (gained > best_) improve(gained, stack_);
      return;
    }
    const bool memo = level > 0 && level + 1 < lists_.size();
    if (memo) {
      set_key(level);
      if (gained + memo_->find(level, key_) <= best_) return;
    }
    expand(level, gained);
    // A finished subtree found nothing above best_: its completions are worth <= best_ - gained.
    if (memo && !stopped_) {
      set_key(level);
      memo_->store(level, key_, best_ - gained);
    }
  }

  // The first column of agent k's list from index `from` on that fits the node at `level`
  // (-1: none): the first bit of its list not blocked by the tasks taken above.
  int first_fitting(std::size_t level, std::size_t k, std::size_t from) const {
    const std::uint64_t* b = &blocked_[level * offset_.back() + offset_[k]];
    const std::size_t words = offset_[k + 1] - offset_[k];
    for (std::size_t w = from / 64; w < words; ++w) {
      std::uint64_t free = ~b[w];
      if (w == from / 64) free &= ~std::uint64_t{0} << (from % 64);
      if (free == 0) continue;
      const std::size_t i = w * 64 + static_cast<std::size_t>(std::countr_zero(free));
      return i < lists_[k].size() ? static_cast<int>(i) : -1;
    }
    return -1;
  }

  // The blocked columns of the agents after `level` once its agent takes `c` (-1: none).
  void block_below(std::size_t level, int c) {
    const std::size_t words = offset_.back();
    const std::size_t from = offset_[level + 1];
    const std::uint64_t* up = &blocked_[level * words];
    std::uint64_t* down = &blocked_[(level + 1) * words];
    std::copy(up + from, up + words, down + from);
    if (c < 0) return;
    for (int t : pool_.tasks_of(c)) {
      const auto& bits = holding_[static_cast<std::size_t>(local_[static_cast<std::size_t>(t)])];
      for (std::size_t w = from; w < words; ++w) down[w] |= bits[w];
    }
  }

  void expand(std::size_t level, double gained) {
    // Each agent from this level on at its best fitting column, and the value of its next.
    const std::size_t n = lists_.size();
    for (std::size_t k = level; k < n; ++k) {
      const int t = first_fitting(level, k, 0);
      const int u = t < 0 ? -1 : first_fitting(level, k, static_cast<std::size_t>(t) + 1);
      top_[k] = t < 0 ? -1 : lists_[k][static_cast<std::size_t>(t)];
      top_value_[k] = t < 0 ? 0.0 : v_[static_cast<std::size_t>(top_[k])];
      next_value_[k] = u < 0 ? 0.0 : v_[static_cast<std::size_t>(lists_[k][static_cast<std::size_t>(u)])];
    }
    bool disjoint = true;
    for (std::size_t a = level; a < n && disjoint; ++a) {
      for (std::size_t b = a + 1; b < n && disjoint; ++b)
        disjoint = top_[a] < 0 || top_[b] < 0 || !pool_.overlap(top_[a], top_[b]);
    }
    if (disjoint) {
      double total = gained;
      for (std::size_t k = level; k < n; ++k) total += top_value_[k];
      if (total > best_) {
        std::vector<int> packing = stack_;
        for (std::size_t k = level; k < n; ++k)
          if (top_[k] >= 0) packing.push_back(top_[k]);
        improve(total, packing);
      }
      return;
    }
    // The agents after this one; pairs matched greedily, each agent in one pair at most.
    double rest = 0.0;
    for (std::size_t k = level + 1; k < n; ++k) {
      rest += top_value_[k];
      paired_[k] = top_[k] < 0;
    }
    for (std::size_t a = level + 1; a < n; ++a) {
      if (paired_[a]) continue;
      for (std::size_t b = a + 1; b < n; ++b) {
        if (paired_[b] || !pool_.overlap(top_[a], top_[b])) continue;
        rest -= std::min(top_value_[a] - next_value_[a], top_value_[b] - next_value_[b]);
        paired_[a] = paired_[b] = true;
        break;
      }
    }
    // This agent's fitting columns, best first.
    const auto& list = lists_[level];
    for (int i = first_fitting(level, level, 0); i >= 0;
         i = first_fitting(level, level, static_cast<std::size_t>(i) + 1)) {
      const int c = list[static_cast<std::size_t>(i)];
      const double v = v_[static_cast<std::size_t>(c)];
      if (gained + v + rest <= best_) break;  // the list is sorted: no later column does better
      flip(c);
      block_below(level, c);
      stack_.push_back(c);
      dfs(level + 1, gained + v);
      stack_.pop_back();
      flip(c);
      if (stopped_) return;
    }
    if (gained + rest > best_) {
      block_below(level, -1);
      dfs(level + 1, gained);
    }
  }

  const ColumnPool& pool_;
  const std::vector<double>& v_;
  std::vector<std::vector<int>> lists_;  // per agent with a column worth more than 0
  std::vector<std::uint64_t> used_;
  std::vector<std::uint64_t> key_;                 // scratch: used_ within reach_ of a level
  std::vector<std::vector<std::uint64_t>> reach_;  // per level: the tasks its agent and later ones can take
  std::optional<MemoTable> memo_;                  // for three agents or more
  std::vector<int> top_;                           // per level, scratch of expand(): best fitting column
  std::vector<double> top_value_, next_value_;     // ... its value and that of the next fitting one
  std::vector<char> paired_;
  std::vector<int> local_;                           // pool row -> its dense number in the group (-1: out of reach)
  std::vector<std::size_t> offset_;                  // agent k's bits: words [offset_[k], offset_[k+1]) of a bit set
  std::vector<std::vector<std::uint64_t>> holding_;  // per dense row: the agents' columns holding it
  std::vector<std::uint64_t> blocked_;               // per level: the agents' columns meeting a task taken above
  std::vector<int> stack_;
  double best_ = 0.0;
  std::vector<int> best_packing_;
  std::vector<std::vector<int>> better_;
  std::int64_t nodes_ = 0;
  std::int64_t cap_ = 0;
  bool stopped_ = false;
  const std::function<bool()>* out_of_time_ = nullptr;
};

}  // namespace

GroupSearchResult search_group(const ColumnPool& pool, const std::vector<int>& agents, const std::vector<double>& value,
                               const std::vector<int>& start, std::int64_t cap,
                               const std::function<bool()>& out_of_time) {
  return GroupSearch(pool, agents, value).run(start, cap, out_of_time);
}

}  // namespace mrta::allocation
