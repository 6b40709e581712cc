#include "mrta/io/movingai_map.hpp"

#include "mrta/core/error.hpp"
#include "mrta/io/map_loader.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mrta::io {

namespace {

// A header line is short ("height 8192"): a line longer than this is not one.
constexpr std::size_t kMovingAiHeaderCap = 256;
// Messages quote at most this many characters of a line.
constexpr std::size_t kMovingAiShownChars = 40;

struct MovingAiFileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// The lines of a file, read in blocks; a line keeps at most `cap` characters in memory, so a
// hostile line costs time, never memory.
class MovingAiLines {
 public:
  MovingAiLines(std::FILE* file, const std::string& path) : file_(file), path_(path), buffer_(std::size_t(1) << 16) {}

  // The next line without its '\n' and one '\r' before it: its first `cap` characters in
  // `text`, its whole length in `length`, and whether it holds only spaces, tabs and carriage
  // returns in `blank`. False when no byte is left (a final '\n' ends the last line; it does
  // not start another).
  bool next(std::string& text, std::size_t cap, std::size_t& length, bool& blank) {
    text.clear();
    length = 0;
    blank = true;
    if (!more()) return false;
    ++line_;
    char last = 0;
    while (more()) {
      const char c = buffer_[pos_++];
      ++consumed_;
      if (c == '\n') break;
      if (text.size() < cap) text.push_back(c);
      ++length;
      last = c;
      if (c != ' ' && c != '\t' && c != '\r') blank = false;
    }
    if (last == '\r') {
      --length;
      if (text.size() > length) text.resize(length);
    }
    return true;
  }

  // 1-based number of the line last returned (0 before the first).
  int line() const { return line_; }
  // Bytes read so far, line ends included.
  std::uintmax_t consumed() const { return consumed_; }

 private:
  bool more() {
    if (pos_ < end_) return true;
    pos_ = 0;
    end_ = std::fread(buffer_.data(), 1, buffer_.size(), file_);
    if (end_ == 0 && std::ferror(file_)) throw InputError(path_, std::string("cannot read: ") + errno_text(errno));
    return end_ > 0;
  }

  std::FILE* file_;
  const std::string& path_;
  std::vector<char> buffer_;
  std::size_t pos_ = 0;
  std::size_t end_ = 0;
  int line_ = 0;
  std::uintmax_t consumed_ = 0;
};

// 0 for passable terrain, 1 for an obstacle, -1 for a character outside the format.
int movingai_terrain(char c) {
  switch (c) {
    case '.':  // passable terrain
    case 'G':  // passable terrain
    case 'S':  // swamp: passable
      return 0;
    case '@':  // out of bounds
    case 'O':  // out of bounds
    case 'T':  // trees
    case 'W':  // water: ground agents cannot cross it
      return 1;
    default:
      return -1;
  }
}

// A character as a message shows it: 'x', a space, a tab, or its byte value.
std::string movingai_char_text(char c) {
  const auto b = static_cast<unsigned char>(c);
  if (c == ' ') return "a space";
  if (c == '\t') return "a tab";
  if (c == '\r') return "a carriage return";
  if (b > 0x20 && b < 0x7f) return std::string("'") + c + "'";
  static const char* const kHex = "0123456789ABCDEF";
  return std::string("byte 0x") + kHex[b >> 4] + kHex[b & 15];
}

// A header line as a message quotes it: printable ASCII kept, other bytes as '?', cut short.
std::string movingai_quote(const std::string& text, std::size_t length) {
  std::string out = "\"";
  for (std::size_t i = 0; i < text.size() && i < kMovingAiShownChars; ++i) {
    const auto b = static_cast<unsigned char>(text[i]);
    out += b >= 0x20 && b < 0x7f ? text[i] : '?';
  }
  if (length > kMovingAiShownChars) out += "...";
  return out + "\"";
}

bool movingai_space(char c) { return c == ' ' || c == '\t'; }

// A header line split into its words, with the 1-based column of each.
struct MovingAiWords {
  std::vector<std::string> words;
  std::vector<int> cols;
};

MovingAiWords movingai_words(const std::string& text) {
  MovingAiWords w;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && movingai_space(text[i])) ++i;
    if (i == text.size()) break;
    const std::size_t start = i;
    while (i < text.size() && !movingai_space(text[i])) ++i;
    w.words.push_back(text.substr(start, i - start));
    w.cols.push_back(int(start) + 1);
  }
  return w;
}

// Reads and parses the whole file; `path` names it in every error.
class MovingAiParser {
 public:
  MovingAiParser(std::FILE* file, const std::string& path, std::uintmax_t size)
      : lines_(file, path), path_(path), size_(size) {}

  GridMap parse() {
    read_type();
    const int height = read_side("height");
    const int width = read_side("width");
    read_map_line();
    // Rows of `width` characters with a '\n' between them: fewer bytes left cannot be a map
    // of this size, so nothing is allocated and the rows are only checked, until one fails.
    std::optional<GridMap> map;
    const std::uintmax_t needed = std::uintmax_t(width) * height + std::uintmax_t(height - 1);
    if (size_ >= lines_.consumed() && size_ - lines_.consumed() >= needed) map.emplace(width, height);
    for (int y = 0; y < height; ++y) read_row(map ? &*map : nullptr, y, width, height);
    read_trailing_lines(height);
    // The file held too few bytes, yet every row was there: it grew while it was read.
    if (!map) throw InputError(path_, "the file changed while it was read");
    return std::move(*map);
  }

 private:
  // The next header line, `key value` with nothing else; returns the value and its column.
  std::string header_value(const char* key, const char* form, int& col) {
    if (!lines_.next(text_, kMovingAiHeaderCap, length_, blank_))
      throw InputError(path_, lines_.line() + 1, 0,
                       std::string("the file ends before the header line \"") + form +
                           "\" (a Moving AI map starts with the lines type octile, height H, width W, map)");
    if (lines_.line() == 1 && text_.compare(0, 3, "\xEF\xBB\xBF") == 0) text_.erase(0, 3);  // a UTF-8 byte-order mark
    const MovingAiWords w = movingai_words(text_);
    if (length_ > kMovingAiHeaderCap || w.words.empty() || w.words[0] != key)
      throw InputError(path_, lines_.line(), 1,
                       std::string("expected the header line \"") + form + "\", got " + movingai_quote(text_, length_) +
                           " (a Moving AI map starts with the lines type octile, height H, width W, map, in that "
                           "order)");
    if (w.words.size() < 2)
      throw InputError(path_, lines_.line(), int(text_.size()) + 1,
                       std::string("\"") + key + "\" needs a value: \"" + form + "\"");
    if (w.words.size() > 2)
      throw InputError(path_, lines_.line(), w.cols[2],
                       "unexpected " + movingai_quote(w.words[2], w.words[2].size()) + " after \"" + key + " " +
                           w.words[1] + "\"; the line is \"" + form + "\"");
    col = w.cols[1];
    return w.words[1];
  }

  void read_type() {
    int col = 0;
    const std::string type = header_value("type", "type octile", col);
    if (type == "octile") return;
    const bool known = type == "tile" || type == "octile_unicost" || type == "hex";
    throw InputError(path_, lines_.line(), col,
                     std::string(known ? "map type \"" : "unknown map type \"") + type +
                         "\": only \"type octile\" maps are read (mrtasim moves on the 8-connected grid, a "
                         "diagonal step costing sqrt(2)); to use the grid as an octile map, change the line to "
                         "\"type octile\"");
  }

  int read_side(const char* key) {
    int col = 0;
    const std::string form = std::string(key) + (key[0] == 'h' ? " H" : " W");
    const std::string value = header_value(key, form.c_str(), col);
    long long n = 0;
    bool digits = !value.empty();
    for (const char c : value) {
      if (c < '0' || c > '9') {
        digits = false;
        break;
      }
      if (n <= kMaxMapSide) n = n * 10 + (c - '0');  // stops growing once past the limit
    }
    const std::string limit = std::to_string(kMaxMapSide);
    if (!digits || n == 0)
      throw InputError(path_, lines_.line(), col,
                       std::string(key) + " must be a positive integer (1.." + limit + "), got " +
                           movingai_quote(value, value.size()));
    if (n > kMaxMapSide)
      throw InputError(path_, lines_.line(), col,
                       std::string(key) + " " + (value.size() > 12 ? value.substr(0, 12) + "..." : value) +
                           " is above the limit of " + limit + " cells a side");
    return int(n);
  }

  void read_map_line() {
    if (!lines_.next(text_, kMovingAiHeaderCap, length_, blank_))
      throw InputError(path_, lines_.line() + 1, 0,
                       "missing the line \"map\" after the width: the file ends before the map's rows");
    const MovingAiWords w = movingai_words(text_);
    if (length_ > kMovingAiHeaderCap || w.words.size() != 1 || w.words[0] != "map")
      throw InputError(
          path_, lines_.line(), 1,
          "missing the line \"map\" after the width (it starts the map's rows), got " + movingai_quote(text_, length_));
  }

  std::string row_name(int y) const { return "map row " + std::to_string(y); }

  static std::string too_few_rows(int rows, int height) {
    return "the map ends after " + std::to_string(rows) + " row" + (rows == 1 ? "" : "s") +
           "; the header says height " + std::to_string(height);
  }

  void read_row(GridMap* map, int y, int width, int height) {
    if (!lines_.next(text_, std::size_t(width), length_, blank_))
      throw InputError(path_, lines_.line() + 1, 0, too_few_rows(y, height));
    const int line = lines_.line();
    if (length_ == 0) {
      // An empty line: the map's end when only blank lines follow, else a row with nothing in it.
      while (lines_.next(text_, 0, length_, blank_))
        if (!blank_)
          throw InputError(path_, line, 1, row_name(y) + " is empty; the header says width " + std::to_string(width));
      throw InputError(path_, line, 0, too_few_rows(y, height));
    }
    for (std::size_t x = 0; x < text_.size(); ++x) {
      const int terrain = movingai_terrain(text_[x]);
      if (terrain < 0)
        throw InputError(path_, line, int(x) + 1,
                         "unknown character " + movingai_char_text(text_[x]) + " in " + row_name(y) +
                             " (a Moving AI map has . G S for passable terrain and @ O T W for obstacles)");
      if (map != nullptr && terrain == 1) map->set_blocked({int(x), y}, true);
    }
    if (length_ != std::size_t(width))
      throw InputError(path_, line, int(std::min(length_, std::size_t(width))) + 1,
                       row_name(y) + " has " + std::to_string(length_) + " character" + (length_ == 1 ? "" : "s") +
                           "; the header says width " + std::to_string(width));
  }

  void read_trailing_lines(int height) {
    while (lines_.next(text_, 0, length_, blank_))
      if (!blank_)
        throw InputError(path_, lines_.line(), 1,
                         "more rows than the header's height " + std::to_string(height) +
                             ": only blank lines may follow the last row");
  }

  MovingAiLines lines_;
  const std::string& path_;
  std::uintmax_t size_;
  std::string text_;
  std::size_t length_ = 0;
  bool blank_ = true;
};

}  // namespace

GridMap load_map_movingai(const std::string& path) {
  // A pipe or a device would block or never end: only regular files are read.
  std::error_code ec;
  if (std::filesystem::exists(path, ec) && !std::filesystem::is_regular_file(path, ec))
    throw InputError(path, "not a regular file");
  const std::unique_ptr<std::FILE, MovingAiFileCloser> file(std::fopen(path.c_str(), "rb"));
  if (file == nullptr) throw InputError(path, std::string("cannot open: ") + errno_text(errno));
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(path, "cannot read: " + ec.message());
  if (size > kMaxMovingAiFileBytes)
    throw InputError(path, "file is " + std::to_string(size) + " bytes; a Moving AI map is read up to " +
                               std::to_string(kMaxMovingAiFileBytes >> 20) + " MiB (8192 x 8192 cells take 64 MiB)");
  return MovingAiParser(file.get(), path, size).parse();
}

}  // namespace mrta::io
