#pragma once
// Reads a combinatorial auction in the text format of the Combinatorial Auction Test Suite
// (CATS; docs/outputs.md, "Combinatorial auctions as input") as a round file, so that the
// winner solvers can be compared on the field's standard instances: goods are tasks, each
// bidder is an agent that wins at most one of its bids.
#include "mrta/core/stop_token.hpp"
#include "mrta/io/round_reader.hpp"

#include <string>
#include <string_view>

namespace mrta::io {

/// True when the text's first word, past blanks, a byte-order mark and `%` comments, is a
/// CATS header word (`goods`, `bids` or `dummy`, in any case) followed by a blank.
bool looks_like_cats(std::string_view text);

/// Parses a CATS file's text; `source` names it in errors. Header words `goods G`, `bids B`
/// and `dummy D` (D defaults to 0), then B bids `NUMBER PRICE GOOD ... #`, goods numbered from
/// 0, those from G on being dummy goods. Bids that share a dummy good are one bidder's (it
/// wins at most one of them), each bid without one is a bidder of its own. Throws
/// mrta::InputError at the offending place ("FILE:LINE:COL: good 17 is out of range ...").
RoundFile parse_cats(const std::string& text, const std::string& source, StopToken stop = {});

}  // namespace mrta::io
