#pragma once
// Output files that are either complete or absent: write to a temporary beside the target,
// then rename over it on commit().
#include <fstream>
#include <string>

namespace mrta::io {

/// A file written in full or not at all. Destroyed without commit(), it leaves nothing.
class AtomicFile {
 public:
  /// Opens `path`.tmp.<pid> for writing; throws mrta::InputError when that fails.
  explicit AtomicFile(std::string path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  /// The stream to write to.
  std::ostream& stream() { return out_; }
  /// Flushes, closes and renames onto the target; throws mrta::InputError on failure.
  void commit();

 private:
  std::string path_;
  std::string tmp_;
  std::ofstream out_;
  bool done_ = false;
};

/// Writes `text` to `path` atomically.
void write_file_atomic(const std::string& path, const std::string& text);

/// Appends one complete line to `path` with a single write(2) on an O_APPEND descriptor, so
/// concurrent or killed writers never leave a torn row. Creates the file if needed.
void append_line(const std::string& path, const std::string& line);

/// Creates a directory and its parents ("" means the current folder: nothing to do); throws
/// mrta::InputError naming it when it cannot be created or written.
void make_dirs(const std::string& path);

}  // namespace mrta::io
