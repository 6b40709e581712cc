#include "mrta/planning/distance_field.hpp"

#include <array>
#include <bit>
#include <functional>
#include <queue>
#include <stdexcept>
#include <utility>

namespace mrta::planning {

namespace {

// A label packs both move counts into one word. The unreached word (all ones) sorts after
// any real label, because real counts stay below the field's all-ones value, so the search
// needs no "unseen" branch. Each codec orders labels by a key and buckets them by the
// integer part of their cost.
template <class Word, int kShift>
struct Packing {
  static constexpr Word kCountMask = (Word{1} << kShift) - 1;
  static constexpr Word kUnreached = ~Word{0};
  static constexpr Word kOrthogonal = 1;
  static constexpr Word kDiagonal = Word{1} << kShift;
  static std::uint64_t orthogonal(Word w) { return w & kCountMask; }
  static std::uint64_t diagonal(Word w) { return w >> kShift; }
  static MoveCount decode(Word w) {
    return MoveCount{static_cast<std::uint32_t>(orthogonal(w)), static_cast<std::uint32_t>(diagonal(w))};
  }
  // Stored words are the label plus one (wrapping), so that the unreached label is stored as 0
  // and a field starts on zeroed memory that nothing has to write (zeroed_array.hpp).
  static Word load(Word stored) { return stored - 1; }
  static Word save(Word label) { return label + 1; }
  // True when one more move of each kind still leaves both counts below kCountMask.
  static bool room(Word w) { return orthogonal(w) + 1 < kCountMask && diagonal(w) + 1 < kCountMask; }
};

// 16-bit counts, keyed in integers: key = a * 2^33 + b * round(sqrt(2) * 2^33) orders
// a + b*sqrt(2) exactly while a, b < 2^16, because |a + b*sqrt(2)| >= 0.35/|b| for integers
// not both 0, which beats the rounding error b/2 / 2^33; key >> 33 is the cost's integer part
// by the same bound. Integer keys measured ~10% faster than comparing double costs.
struct Narrow : Packing<std::uint32_t, 16> {
  static constexpr int kFraction = 33;
  static constexpr std::uint64_t kSqrt2 = 12148002000ull;  // round(sqrt(2) * 2^33)
  static std::uint64_t key(std::uint32_t w) { return (orthogonal(w) << kFraction) + diagonal(w) * kSqrt2; }
  static std::uint64_t bucket(std::uint64_t key) { return key >> kFraction; }
};

// 32-bit counts, keyed by the double cost: costs of distinct counts differ by more than
// double rounding while costs stay below ~1e7 (the bound above against 2^-52 relative error),
// which only a maze of many millions of cells could exceed.
struct Wide : Packing<std::uint64_t, 32> {
  static double key(std::uint64_t w) { return decode(w).cost(); }
  static std::uint64_t bucket(double key) { return static_cast<std::uint64_t>(key); }
};

// The direction steps of a graph, copied once per search so the inner loop keeps them in
// registers or on the stack (bucket pushes would otherwise force a reload from the graph).
using Offsets = std::array<std::ptrdiff_t, GridGraph::kDirections>;

Offsets offsets_of(const GridGraph& graph) {
  Offsets o{};
  for (int d = 0; d < GridGraph::kDirections; ++d) o[d] = graph.offset(d);
  return o;
}

// Relaxes the moves out of settled cell i; false when a count would overflow the codec.
template <class C, class Word>
bool expand(const GridGraph& graph, const Offsets& offsets, std::uint32_t i, Word* labels,
            std::vector<std::uint32_t> (&ring)[3]) {
  const Word w = C::load(labels[i]);
  if (!C::room(w)) return false;
  const Word via[2] = {w + C::kOrthogonal, w + C::kDiagonal};
  const decltype(C::key(w)) key[2] = {C::key(via[0]), C::key(via[1])};
  const std::uint64_t bucket[2] = {C::bucket(key[0]), C::bucket(key[1])};
  std::vector<std::uint32_t>* into[2] = {&ring[bucket[0] % 3], &ring[bucket[1] % 3]};
  auto relax = [&](int d) {
    const int kind = d >> 2;  // 0 orthogonal, 1 diagonal
    const auto n = static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(i) + offsets[d]);
    const auto old = C::key(C::load(labels[n]));
    if (key[kind] < old) {
      // A cell already queued in this bucket keeps its one entry there; the unreached
      // label's bucket is never a real one.
      if (C::bucket(old) != bucket[kind]) into[kind]->push_back(n);
      labels[n] = C::save(via[kind]);
    }
  };
  const unsigned moves = graph.moves(i);
  if (moves == 0xFF) {  // open ground, most cells: every move, in the same order, unrolled
    relax(0), relax(1), relax(2), relax(3), relax(4), relax(5), relax(6), relax(7);
    return true;
  }
  for (unsigned mask = moves; mask != 0; mask &= mask - 1) relax(std::countr_zero(mask));
  return true;
}

// Dijkstra with a bucket queue of bucket width 1 (the cheapest move), in the labels
// themselves: a cell settled in bucket k only improves cells into buckets k+1 and k+2
// (cost + sqrt(2) < k + 3), so three buckets in a ring suffice and cells within one bucket
// cannot improve each other (no order inside a bucket). Keys order labels exactly, so the optimum found is the unique
// optimal pair of counts and its cost has the bits of octile_cost(). Stale queue entries are skipped when popped.
//
// The search grows a bucket at a time from where it stopped (`next`, the ring, the labels):
// once every bucket below k is expanded, the labels in bucket k are final, since no later
// expansion reaches below k + 1. It stops before bucket `next` when the label of `until` is
// final (kEverything: never), or when the ring is empty: then `complete` is set. done[k] counts
// the cells expanded in buckets below k; the expansion order, and so done, is the same however
// the growth is cut. Returns false when a count overflowed the codec.
constexpr std::uint32_t kEverything = ~std::uint32_t{0};

template <class C, class Word>
struct Growth {
  ZeroedArray<Word>& labels;
  std::vector<std::uint32_t> (&ring)[3];
  std::uint64_t& next;
  std::vector<std::uint64_t>& done;
  std::uint64_t& expanded;
};

template <class C, class Word>
void seed(const GridGraph& graph, std::uint32_t goal, Growth<C, Word> g) {
  g.labels = ZeroedArray<Word>(graph.size());  // every label unreached
  for (auto& bucket : g.ring) bucket.clear();
  g.labels[goal] = C::save(0);
  g.ring[0].push_back(goal);
  g.next = 0;
  g.done.assign(1, 0);
  g.expanded = 0;
}

template <class C, class Word>
bool grow_labels(const GridGraph& graph, Growth<C, Word> g, std::uint32_t until, bool& complete) {
  const Offsets offsets = offsets_of(graph);
  Word* const data = g.labels.data();
  for (;;) {
    if (g.ring[0].empty() && g.ring[1].empty() && g.ring[2].empty()) {
      complete = true;
      return true;
    }
    if (until != kEverything && C::bucket(C::key(C::load(data[until]))) <= g.next) return true;
    std::vector<std::uint32_t>& bucket = g.ring[g.next % 3];
    // Index loop: expand() never appends to bucket k, but the loop stays valid if it did.
    for (std::size_t j = 0; j < bucket.size(); ++j) {
      const std::uint32_t i = bucket[j];
      if (C::bucket(C::key(C::load(data[i]))) != g.next) continue;  // settled earlier in a lower bucket
      if (!expand<C>(graph, offsets, i, data, g.ring)) return false;
      ++g.expanded;
    }
    bucket.clear();
    ++g.next;
    g.done.push_back(g.expanded);
  }
}

// The dynamic Dijkstra repair of a field (docs/method.md, "Field repair"). Labels are exact
// distances on `before`; the change alters only moves out of the cells it touches (the flipped
// cells and their 8 neighbours: a diagonal move also needs its two corner cells). Phase 1
// marks every cell whose label rested on a lost move: the source of a tight lost move, and
// transitively every cell with a tight move onto a marked one (descendants in the old
// shortest-path graph); every other label stays attainable. Phase 2 forgets the marked labels
// and seeds them, and the sources of new moves, from their neighbours; phase 3 runs Dijkstra
// from the seeds. Unmarked labels are upper bounds and every changed one is propagated, so
// the result is the unique optimum, as a new build finds it. Returns the cells expanded, or
// nothing when a count would outgrow the codec or more than `max_forgotten` labels are lost.
template <class C, class Word>
std::optional<std::uint64_t> repair_labels(const GridGraph& before, const GridGraph& after,
                                           const std::vector<Cell>& changed, ZeroedArray<Word>& stored, FieldScratch& s,
                                           std::size_t max_forgotten) {
  const GridMap& map = after.map();
  auto label = [&](std::uint32_t i) { return C::load(stored[i]); };
  s.marks.resize(after.size(), 0);
  s.touched.clear();
  s.affected.clear();
  auto touch = [&](Cell c) {
    if (!map.in_bounds(c)) return;
    const std::uint32_t i = after.index(c);
    if ((s.marks[i] & 1) == 0) {
      s.marks[i] |= 1;
      s.touched.push_back(i);
    }
  };
  auto mark = [&](std::uint32_t i) {
    if ((s.marks[i] & 2) == 0) {
      s.marks[i] |= 2;
      s.affected.push_back(i);
    }
  };
  auto neighbour = [&](std::uint32_t i, int d) {
    return static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(i) + after.offset(d));
  };
  // label[u] == label[v] + the move u -> v (of direction d's kind)
  auto tight = [&](std::uint32_t u, std::uint32_t v, int d) {
    if (label(u) == C::kUnreached || label(v) == C::kUnreached) return false;
    MoveCount want = C::decode(label(v));
    ++(GridGraph::diagonal(d) ? want.diagonal : want.orthogonal);
    return C::decode(label(u)) == want;
  };
  for (const Cell& c : changed) {
    touch(c);
    for (int d = 0; d < GridGraph::kDirections; ++d)
      touch(Cell{c.x + GridGraph::step(d).x, c.y + GridGraph::step(d).y});
  }
  // Phase 1: labels that lost their support.
  for (const std::uint32_t u : s.touched) {
    if (map.blocked(after.cell(u)) && label(u) != C::kUnreached) mark(u);
    for (unsigned lost = before.moves(u) & ~after.moves(u); lost != 0; lost &= lost - 1) {
      const int d = std::countr_zero(lost);
      if (tight(u, neighbour(u, d), d)) mark(u);
    }
  }
  for (std::size_t j = 0; j < s.affected.size(); ++j) {
    const std::uint32_t a = s.affected[j];
    for (unsigned mask = before.moves(a); mask != 0; mask &= mask - 1) {
      const int d = std::countr_zero(mask);
      const std::uint32_t n = neighbour(a, d);
      if ((s.marks[n] & 2) == 0 && tight(n, a, d)) mark(n);
    }
  }
  if (s.affected.size() > max_forgotten) {  // a new build is faster (bench_planning)
    for (const std::uint32_t i : s.touched) s.marks[i] = 0;
    for (const std::uint32_t i : s.affected) s.marks[i] = 0;
    return std::nullopt;
  }
  for (const std::uint32_t a : s.affected) stored[a] = C::save(C::kUnreached);
  // Phase 2: seeds from the unmarked neighbours and across new moves.
  using Key = decltype(C::key(Word{}));
  std::priority_queue<std::pair<Key, std::uint32_t>, std::vector<std::pair<Key, std::uint32_t>>, std::greater<>> open;
  bool overflow = false;
  auto offer = [&](std::uint32_t to, std::uint32_t from, int d) {
    const Word w = label(from);
    if (w == C::kUnreached) return;
    if (!C::room(w)) {
      overflow = true;
      return;
    }
    const Word via = w + (GridGraph::diagonal(d) ? C::kDiagonal : C::kOrthogonal);
    if (C::key(via) < C::key(label(to))) {
      stored[to] = C::save(via);
      open.emplace(C::key(via), to);
    }
  };
  for (const std::uint32_t a : s.affected)
    for (unsigned mask = after.moves(a); mask != 0; mask &= mask - 1) {
      const int d = std::countr_zero(mask);
      offer(a, neighbour(a, d), d);
    }
  for (const std::uint32_t u : s.touched)
    for (unsigned gained = after.moves(u) & ~before.moves(u); gained != 0; gained &= gained - 1) {
      const int d = std::countr_zero(gained);
      offer(u, neighbour(u, d), d);
    }
  for (const std::uint32_t i : s.touched) s.marks[i] = 0;
  for (const std::uint32_t i : s.affected) s.marks[i] = 0;
  // Phase 3: Dijkstra from the seeds; stale entries are skipped.
  std::uint64_t expanded = s.affected.size();
  while (!open.empty() && !overflow) {
    const auto [key, i] = open.top();
    open.pop();
    if (key != C::key(label(i))) continue;
    ++expanded;
    for (unsigned mask = after.moves(i); mask != 0; mask &= mask - 1) {
      const int d = std::countr_zero(mask);
      offer(neighbour(i, d), i, d);
    }
  }
  if (overflow) return std::nullopt;
  return expanded;
}

}  // namespace

DistanceField::DistanceField(const GridGraph& graph, Cell goal) : goal_(goal) { build(graph); }

DistanceField::DistanceField(const GridGraph& graph, Cell goal, Lazy) : goal_(goal) { start(graph); }

DistanceField::DistanceField(const DistanceField& other) : goal_(other.goal_) {
  const std::lock_guard lock(other.mutex_);
  complete_.store(other.complete_.load());
  bytes_.store(other.bytes_.load());
  charges_ = other.charges_;
  expanded_ = other.expanded_;
  next_ = other.next_;
  done_ = other.done_;
  for (int k = 0; k < 3; ++k) frontier_[k] = other.frontier_[k];
  narrow_ = other.narrow_;
  wide_ = other.wide_;
}

void DistanceField::start(const GridGraph& graph) {
  narrow_ = {};
  wide_ = {};
  for (auto& bucket : frontier_) std::vector<std::uint32_t>().swap(bucket);
  charges_ = true;
  if (graph.map().blocked(goal_)) {
    narrow_ = ZeroedArray<std::uint32_t>(graph.size());  // every label unreached
    expanded_ = 0;
    next_ = 0;
    done_.assign(1, 0);
    complete_.store(true, std::memory_order_release);
  } else {
    seed(graph, graph.index(goal_), Growth<Narrow, std::uint32_t>{narrow_, frontier_, next_, done_, expanded_});
    complete_.store(false, std::memory_order_release);
  }
  bytes_.store(narrow_.bytes(), std::memory_order_release);
}

// Grows in the 16-bit codec; on an overflow starts again in the 64-bit one (the same buckets,
// so the same order and counts) and grows that as far.
void DistanceField::grow(const GridGraph& graph, std::uint32_t until) const {
  if (complete_.load(std::memory_order_relaxed)) return;
  bool complete = false;
  if (wide_.empty()) {
    if (grow_labels(graph, Growth<Narrow, std::uint32_t>{narrow_, frontier_, next_, done_, expanded_}, until,
                    complete)) {
      if (complete) finish();
      return;
    }
    narrow_ = {};  // release the 16-bit attempt
    seed(graph, graph.index(goal_), Growth<Wide, std::uint64_t>{wide_, frontier_, next_, done_, expanded_});
    bytes_.store(wide_.bytes(), std::memory_order_release);
  }
  // The 64-bit counts cannot overflow on any map that fits in memory.
  grow_labels(graph, Growth<Wide, std::uint64_t>{wide_, frontier_, next_, done_, expanded_}, until, complete);
  if (complete) finish();
}

void DistanceField::finish() const {
  for (auto& bucket : frontier_) std::vector<std::uint32_t>().swap(bucket);
  complete_.store(true, std::memory_order_release);
}

void DistanceField::build(const GridGraph& graph) {
  start(graph);
  grow(graph, kEverything);
}

std::uint64_t DistanceField::repair(const GridGraph& before, const GridGraph& after, const std::vector<Cell>& changed,
                                    FieldScratch& scratch) {
  if (!is_complete()) {  // a lazy field still growing: cheaper to grow again on the new map
    start(after);
    return 0;
  }
  charges_ = false;  // what the labels cost from here on is the return value
  const bool was_blocked = before.map().blocked(goal_);
  if (after.map().blocked(goal_)) {
    if (!was_blocked) build(after);  // every label unreached
    charges_ = false;
    return 0;
  }
  // The repair's heap costs more per cell than a build's bucket queue: past a third of the
  // cells the last build reached, building anew is faster (bench_planning, docs/results.md).
  const std::size_t max_forgotten = expanded_ / 3;
  std::optional<std::uint64_t> expanded;
  if (!was_blocked)
    expanded = wide_.empty() ? repair_labels<Narrow>(before, after, changed, narrow_, scratch, max_forgotten)
                             : repair_labels<Wide>(before, after, changed, wide_, scratch, max_forgotten);
  if (expanded) {
    bytes_.store(memory_size(), std::memory_order_release);
    return *expanded;
  }
  build(after);
  charges_ = false;
  return expanded_;
}

std::optional<MoveCount> DistanceField::stored(std::uint32_t i) const {
  if (!wide_.empty()) {
    const std::uint64_t w = Wide::load(wide_[i]);
    if (w == Wide::kUnreached) return std::nullopt;
    return Wide::decode(w);
  }
  const std::uint32_t w = Narrow::load(narrow_[i]);
  if (w == Narrow::kUnreached) return std::nullopt;
  return Narrow::decode(w);
}

// Only for a final label: its bucket is at most the next one to expand, which done_ holds.
DistanceField::Reading DistanceField::label(std::uint32_t i) const {
  Reading r;
  r.moves = stored(i);
  if (!charges_) return r;
  if (!r.moves) {
    r.expanded = expanded_;
  } else {
    const std::uint64_t bucket = wide_.empty() ? Narrow::bucket(Narrow::key(Narrow::load(narrow_[i])))
                                               : Wide::bucket(Wide::key(Wide::load(wide_[i])));
    r.expanded = done_[static_cast<std::size_t>(bucket)];
  }
  return r;
}

DistanceField::Reading DistanceField::read(const GridGraph& graph, std::uint32_t i) const {
  if (is_complete()) return label(i);
  const std::lock_guard lock(mutex_);
  grow(graph, i);
  return label(i);
}

std::optional<MoveCount> DistanceField::moves(std::uint32_t i) const {
  if (!is_complete()) throw std::logic_error("DistanceField::moves: the field is still growing (use read)");
  return label(i).moves;
}

void DistanceField::complete(const GridGraph& graph) const {
  if (is_complete()) return;
  const std::lock_guard lock(mutex_);
  grow(graph, kEverything);
}

std::uint64_t DistanceField::expanded() const {
  if (is_complete()) return expanded_;
  const std::lock_guard lock(mutex_);
  return expanded_;
}

std::vector<Cell> DistanceField::descend(const GridGraph& graph, Cell from) const {
  if (graph.map().blocked(from)) return {};
  if (is_complete()) return walk_down(graph, from);
  const std::lock_guard lock(mutex_);
  grow(graph, graph.index(from));
  // Below a final label every label on an optimal path is final too (it is smaller), and a
  // label not yet final is never exactly one move below a final one: the walk is that of the
  // whole field.
  return walk_down(graph, from);
}

// Each step goes to a neighbour whose label is exactly one move less; one exists for every
// reached cell but the goal, because its label came from such a neighbour.
std::vector<Cell> DistanceField::walk_down(const GridGraph& graph, Cell from) const {
  std::vector<Cell> path;
  std::uint32_t i = graph.index(from);
  std::optional<MoveCount> m = stored(i);
  if (!m) return path;
  path.reserve(m->orthogonal + m->diagonal + 1);
  path.push_back(from);
  while (m->orthogonal + m->diagonal > 0) {
    bool stepped = false;
    for (unsigned mask = graph.moves(i); mask != 0 && !stepped; mask &= mask - 1) {
      const int d = std::countr_zero(mask);
      MoveCount want = *m;
      --(GridGraph::diagonal(d) ? want.diagonal : want.orthogonal);
      const auto n = static_cast<std::uint32_t>(static_cast<std::ptrdiff_t>(i) + graph.offset(d));
      if (stored(n) == want) {  // a label not yet final is never exactly this
        i = n;
        m = want;
        stepped = true;
      }
    }
    if (!stepped) return {};  // never for a consistent field
    path.push_back(graph.cell(i));
  }
  return path;
}

std::size_t DistanceField::memory_size() const { return narrow_.bytes() + wide_.bytes(); }

}  // namespace mrta::planning
