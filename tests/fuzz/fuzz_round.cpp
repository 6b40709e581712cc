// libFuzzer target for the round reader: the input is a round file's text (JSON, or YAML when
// it does not open with '{' or '[', or a CATS auction when it opens with a CATS header word). Any exception but
// mrta::InputError aborts, and so does an accepted round that breaks what the reader promises (round_reader.hpp):
// distinct ids, bids of listed agents on announced tasks, each task once in a bid, a finite utility or -infinity.
#include "fuzz_support.hpp"
#include "mrta/io/round_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_set>

namespace {

void check(bool ok, const char* what) {
  if (!ok) mrta::fuzz::die("fuzz_round", std::string("accepted a round that breaks the reader's promise: ") + what);
}

void check_round(const mrta::io::RoundFile& r) {
  const std::unordered_set<mrta::TaskId> tasks(r.tasks.begin(), r.tasks.end());
  const std::unordered_set<mrta::AgentId> agents(r.agents.begin(), r.agents.end());
  check(tasks.size() == r.tasks.size(), "distinct task ids");
  check(agents.size() == r.agents.size(), "distinct agent ids");
  check(std::all_of(r.tasks.begin(), r.tasks.end(), [](mrta::TaskId t) { return t >= 0; }), "non-negative task ids");
  for (const mrta::io::RoundBid& b : r.bids) {
    check(agents.contains(b.agent), "a bid of a listed agent");
    std::unordered_set<mrta::TaskId> mine;
    for (mrta::TaskId t : b.tasks) {
      check(tasks.contains(t), "a bid on announced tasks");
      check(mine.insert(t).second, "each task once in a bid");
    }
    check(std::isfinite(b.utility) || b.utility == -INFINITY, "a finite utility or -infinity");
  }
  check(!r.program_objective || std::isfinite(*r.program_objective), "a finite program objective");
  check(r.time >= 0, "a non-negative time");
  if (!r.cats) return;
  // A CATS auction: bids with distinct numbers >= 0 and at least one good, bidders 0..N-1.
  std::unordered_set<std::int64_t> numbers;
  for (const mrta::io::RoundBid& b : r.bids) {
    check(b.number >= 0 && numbers.insert(b.number).second, "distinct bid numbers >= 0");
    check(!b.tasks.empty(), "a bid on at least one good");
    check(std::isfinite(b.utility), "a finite price");
  }
  for (std::size_t a = 0; a < r.agents.size(); ++a)
    check(r.agents[a] == static_cast<mrta::AgentId>(a), "bidders numbered 0..N-1");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  mrta::fuzz::expect_input_error_only("fuzz_round",
                                      [&] { check_round(mrta::io::parse_round(text, "fuzz/round.json")); });
  return 0;
}
