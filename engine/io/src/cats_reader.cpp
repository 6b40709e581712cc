// Reading a combinatorial auction in the CATS text format (cats_reader.hpp, docs/outputs.md).
// The format is a stream of blank-separated words: `%` starts a comment to the end of the
// line, `#` ends a bid, header words are matched in any case. Readings where the format's
// description is silent are in docs/method.md ("Combinatorial auctions as rounds").
#include "mrta/io/cats_reader.hpp"

#include "mrta/core/error.hpp"
#include "mrta/io/did_you_mean.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <unordered_map>
#include <unordered_set>

namespace mrta::io {

// A named namespace, not an anonymous one: unity builds put several sources in one unit.
namespace cats_text {

constexpr std::int64_t kMaxGoods = std::numeric_limits<std::int32_t>::max();  // goods and dummy goods together

struct Word {
  std::string_view text;
  int line = 0;
  int column = 0;
};

bool blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v'; }

/// The words of the text with their places, past a byte-order mark and comments.
class Words {
 public:
  explicit Words(std::string_view text) : text_(text) {
    if (text_.substr(0, 3) == "\xEF\xBB\xBF") pos_ = 3;
  }

  std::optional<Word> next() {
    for (;;) {
      if (pos_ >= text_.size()) return std::nullopt;
      const char c = text_[pos_];
      if (c == '\n') {
        ++line_;
        line_start_ = ++pos_;
      } else if (blank(c)) {
        ++pos_;
      } else if (c == '%') {
        while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
      } else {
        break;
      }
    }
    const std::size_t start = pos_;
    const int column = static_cast<int>(start - line_start_) + 1;
    if (text_[pos_] == '#') {
      ++pos_;
    } else {
      while (pos_ < text_.size() && !blank(text_[pos_]) && text_[pos_] != '%' && text_[pos_] != '#') ++pos_;
    }
    return Word{text_.substr(start, pos_ - start), line_, column};
  }

  /// The place just past the last word read.
  Word end() const { return Word{{}, line_, static_cast<int>(pos_ - line_start_) + 1}; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  std::size_t line_start_ = 0;
  int line_ = 1;
};

std::string lower(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::optional<std::int64_t> integer(std::string_view s) {
  std::int64_t v = 0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc{} || end != s.data() + s.size()) return std::nullopt;
  return v;
}

bool is_header_word(std::string_view s) {
  const std::string w = lower(s);
  return w == "goods" || w == "bids" || w == "dummy";
}

class CatsReader {
 public:
  CatsReader(const std::string& text, const std::string& source, StopToken stop)
      : words_(text), source_(source), stop_(stop) {}

  RoundFile read() {
    RoundFile out;
    out.cats = true;
    std::optional<Word> w = header();
    out.goods = goods_;
    out.dummy_goods = dummy_;
    const std::int64_t all_goods = goods_ + dummy_;
    std::unordered_map<std::int64_t, Word> numbers;  // bid number -> where it was first written
    std::unordered_set<std::int32_t> in_bid;
    for (; w; w = words_.next()) {
      if ((out.bids.size() & 1023) == 0) stop_.throw_if_requested();
      const Word at = *w;
      const std::optional<std::int64_t> number = integer(at.text);
      if (!number || *number < 0)
        fail(at, "a bid opens with its number (an integer >= 0), got '" + std::string(at.text) + "'");
      if (static_cast<std::int64_t>(out.bids.size()) >= bids_)
        fail(at, "more bids than the header's 'bids " + std::to_string(bids_) + "'");
      if (const auto [it, fresh] = numbers.emplace(*number, at); !fresh)
        fail(at, "bid number " + std::to_string(*number) + " twice (first at line " + std::to_string(it->second.line) +
                     ")");
      RoundBid bid;
      bid.number = *number;
      const std::optional<Word> price = words_.next();
      if (!price || price->text == "#") fail(price ? *price : words_.end(), bid_name(bid) + " has no price");
      bid.utility = real(*price, bid);
      in_bid.clear();
      std::optional<Word> g = words_.next();
      for (; g && g->text != "#"; g = words_.next()) {
        const std::optional<std::int64_t> good = integer(g->text);
        if (!good) fail(*g, "a good is an integer, got '" + std::string(g->text) + "' in " + bid_name(bid));
        if (*good < 0 || *good >= all_goods)
          fail(*g, "good " + std::to_string(*good) + " is out of range in " + bid_name(bid) + ": the header has " +
                       std::to_string(goods_) + " goods and " + std::to_string(dummy_) + " dummy goods (0.." +
                       std::to_string(all_goods - 1) + ")");
        if (!in_bid.insert(static_cast<std::int32_t>(*good)).second)
          fail(*g, "good " + std::to_string(*good) + " twice in " + bid_name(bid));
        bid.tasks.push_back(static_cast<TaskId>(*good));
      }
      if (!g) fail(at, bid_name(bid) + " has no closing '#'");
      if (bid.tasks.empty()) fail(*g, bid_name(bid) + " names no goods");
      out.bids.push_back(std::move(bid));
    }
    if (static_cast<std::int64_t>(out.bids.size()) < bids_)
      fail(words_.end(),
           "the header announces " + std::to_string(bids_) + " bids, the file has " + std::to_string(out.bids.size()));
    assign_bidders(out);
    return out;
  }

 private:
  [[noreturn]] void fail(const Word& at, const std::string& message) const {
    throw InputError(source_, at.line, at.column, message);
  }

  static std::string bid_name(const RoundBid& bid) { return "bid " + std::to_string(bid.number); }

  double real(const Word& at, const RoundBid& bid) const {
    double v = 0.0;
    const auto [end, ec] = std::from_chars(at.text.data(), at.text.data() + at.text.size(), v);
    if (ec != std::errc{} || end != at.text.data() + at.text.size() || !std::isfinite(v))
      fail(at, "the price of " + bid_name(bid) + " must be a finite number, got '" + std::string(at.text) + "'");
    if (std::abs(v) > kMaxUtility)
      fail(at, "the price of " + bid_name(bid) + " must be within -1e15..1e15, got '" + std::string(at.text) + "'");
    return v;
  }

  // Reads the header words; returns the first word past them (a bid's number), if any.
  std::optional<Word> header() {
    std::optional<Word> w = words_.next();
    bool seen_goods = false, seen_bids = false, seen_dummy = false;
    while (w && !w->text.empty() && std::isalpha(static_cast<unsigned char>(w->text[0]))) {
      const std::string name = lower(w->text);
      bool* seen = name == "goods"   ? &seen_goods
                   : name == "bids"  ? &seen_bids
                   : name == "dummy" ? &seen_dummy
                                     : nullptr;
      if (name == "maximums")
        fail(*w, "a multi-unit auction ('maximums') is not supported: each good is sold at most once here");
      if (!seen)
        fail(*w, "unknown header word '" + std::string(w->text) + "'" +
                     suggestion(name, std::vector<std::string_view>{"goods", "bids", "dummy"}));
      if (*seen) fail(*w, "'" + name + "' twice in the header");
      *seen = true;
      const std::optional<Word> value = words_.next();
      const std::optional<std::int64_t> n = value ? integer(value->text) : std::nullopt;
      if (!n || *n < 0 || *n > kMaxGoods)
        fail(value ? *value : words_.end(), "'" + name + "' takes a whole number from 0 to " +
                                                std::to_string(kMaxGoods) +
                                                (value ? ", got '" + std::string(value->text) + "'" : ""));
      (name == "goods" ? goods_ : name == "bids" ? bids_ : dummy_) = *n;
      w = words_.next();
    }
    const Word at = w ? *w : words_.end();
    if (!seen_goods) fail(at, "the header has no 'goods N' (the number of goods)");
    if (!seen_bids) fail(at, "the header has no 'bids N' (the number of bids)");
    if (goods_ + dummy_ > kMaxGoods)
      fail(at, "goods and dummy goods together must be at most " + std::to_string(kMaxGoods));
    return w;
  }

  // Bidders: bids holding dummy goods belong to the bidder of their lowest one (all of them
  // hold it, so at most one of them can win, as the dummy good already says); each bid without
  // one is a bidder of its own. A dummy good that only ever appears as its bids' lowest says
  // no more than their bidder's row and is left out (a bid of dummy goods alone keeps its
  // lowest, so that it still holds a task); any other stays a task.
  void assign_bidders(RoundFile& out) const {
    std::unordered_map<std::int32_t, AgentId> bidder_of;  // lowest dummy good -> bidder
    std::vector<std::int32_t> lowest(out.bids.size(), -1);
    std::unordered_set<std::int32_t> needed;
    AgentId bidders = 0;
    for (std::size_t b = 0; b < out.bids.size(); ++b) {
      RoundBid& bid = out.bids[b];
      for (TaskId t : bid.tasks) {
        if (t >= goods_ && (lowest[b] < 0 || t < lowest[b])) lowest[b] = t;
      }
      if (lowest[b] < 0) {
        bid.agent = bidders++;
        continue;
      }
      const auto [it, fresh] = bidder_of.emplace(lowest[b], bidders);
      if (fresh) ++bidders;
      bid.agent = it->second;
      for (TaskId t : bid.tasks) {
        if (t >= goods_ && t != lowest[b]) needed.insert(t);
      }
    }
    std::vector<TaskId> tasks;
    for (std::size_t b = 0; b < out.bids.size(); ++b) {
      RoundBid& bid = out.bids[b];
      std::vector<TaskId> kept;
      for (TaskId t : bid.tasks) {
        if (t < goods_ || needed.count(t)) kept.push_back(t);
      }
      if (kept.empty()) kept.push_back(lowest[b]);
      bid.tasks = std::move(kept);
      tasks.insert(tasks.end(), bid.tasks.begin(), bid.tasks.end());
    }
    std::sort(tasks.begin(), tasks.end());
    tasks.erase(std::unique(tasks.begin(), tasks.end()), tasks.end());
    out.tasks = std::move(tasks);
    out.agents.resize(static_cast<std::size_t>(bidders));
    for (AgentId a = 0; a < bidders; ++a) out.agents[static_cast<std::size_t>(a)] = a;
  }

  Words words_;
  const std::string& source_;
  StopToken stop_;
  std::int64_t goods_ = 0, bids_ = 0, dummy_ = 0;
};

}  // namespace cats_text

bool looks_like_cats(std::string_view text) {
  cats_text::Words words(text);
  const std::optional<cats_text::Word> first = words.next();
  if (!first || !cats_text::is_header_word(first->text)) return false;
  const std::size_t after = static_cast<std::size_t>(first->text.data() - text.data()) + first->text.size();
  return after < text.size() && cats_text::blank(text[after]);
}

RoundFile parse_cats(const std::string& text, const std::string& source, StopToken stop) {
  return cats_text::CatsReader(text, source, stop).read();
}

}  // namespace mrta::io
