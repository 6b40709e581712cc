#include "mrta/io/atomic_file.hpp"

#include "mrta/core/error.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace mrta::io {

namespace {
std::string errno_text() { return std::strerror(errno); }
}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  tmp_ = path_ + ".tmp." + std::to_string(::getpid());
  out_.open(tmp_, std::ios::binary | std::ios::trunc);
  if (!out_) throw InputError(path_, "cannot write: " + errno_text());
}

AtomicFile::~AtomicFile() {
  if (done_) return;
  out_.close();
  std::remove(tmp_.c_str());
}

void AtomicFile::commit() {
  if (done_) return;
  out_.flush();
  const bool written = static_cast<bool>(out_);
  out_.close();
  done_ = true;  // from here on the temporary is either renamed or removed below
  if (!written || out_.fail()) {
    const std::string why = errno_text();
    std::remove(tmp_.c_str());
    throw InputError(path_, "cannot write: " + why);
  }
  if (std::rename(tmp_.c_str(), path_.c_str()) != 0) {
    const std::string why = errno_text();
    std::remove(tmp_.c_str());
    throw InputError(path_, "cannot replace file: " + why);
  }
}

void write_file_atomic(const std::string& path, const std::string& text) {
  AtomicFile file(path);
  file.stream().write(text.data(), static_cast<std::streamsize>(text.size()));
  file.commit();
}

void append_line(const std::string& path, const std::string& line) {
  std::string row = line;
  if (row.empty() || row.back() != '\n') row += '\n';
  const int fd = ::open(path.c_str(), O_WRONLY | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError(path, "cannot append: " + errno_text());
  ssize_t n = 0;
  do {
    n = ::write(fd, row.data(), row.size());
  } while (n < 0 && errno == EINTR);
  // Retrying a short write would split the row into two writes; report it instead.
  const std::string why = n < 0 ? errno_text() : "short write (disk full?)";
  ::close(fd);
  if (n != static_cast<ssize_t>(row.size())) throw InputError(path, "cannot append: " + why);
}

void make_dirs(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) return;  // the parent of a bare file name: the current folder
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw InputError(path, "cannot create folder: " + ec.message());
  if (!fs::is_directory(path, ec)) throw InputError(path, "exists and is not a folder");
  if (::access(path.c_str(), W_OK | X_OK) != 0) throw InputError(path, "folder is not writable: " + errno_text());
}

}  // namespace mrta::io
