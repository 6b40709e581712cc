#pragma once
// An array of unsigned words that starts all zero without writing its memory: a large one is
// mapped from the kernel's zero pages, so only the pages the owner writes ever become resident.
// Distance fields use it so that a lazy field (distance_field.hpp) of a large map costs memory
// and time for the cells it reached, not for the whole map.
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <new>
#include <utility>

#include <sys/mman.h>

namespace mrta::planning {

template <class Word>
class ZeroedArray {
 public:
  ZeroedArray() = default;
  /// `n` words, all zero.
  explicit ZeroedArray(std::size_t n) { allocate(n); }
  ZeroedArray(const ZeroedArray& other) {
    allocate(other.size_);
    if (size_ > 0) std::memcpy(data_, other.data_, size_ * sizeof(Word));
  }
  ZeroedArray(ZeroedArray&& other) noexcept { swap(other); }
  ZeroedArray& operator=(ZeroedArray other) noexcept {
    swap(other);
    return *this;
  }
  ~ZeroedArray() { release(); }

  void swap(ZeroedArray& other) noexcept {
    std::swap(data_, other.data_);
    std::swap(size_, other.size_);
    std::swap(mapped_, other.mapped_);
  }

  Word* data() { return data_; }
  const Word* data() const { return data_; }
  Word& operator[](std::size_t i) { return data_[i]; }
  const Word& operator[](std::size_t i) const { return data_[i]; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  /// Bytes the array spans (resident or not).
  std::size_t bytes() const { return size_ * sizeof(Word); }

 private:
  // Below this size the C allocator's zeroing is cheap and keeps small arrays off whole pages.
  static constexpr std::size_t kMapBytes = std::size_t{1} << 20;

  void allocate(std::size_t n) {
    if (n == 0) return;
    const std::size_t bytes = n * sizeof(Word);
    if (bytes >= kMapBytes) {
      void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
      if (p == MAP_FAILED) throw std::bad_alloc();
      data_ = static_cast<Word*>(p);
      mapped_ = true;
    } else {
      data_ = static_cast<Word*>(std::calloc(n, sizeof(Word)));
      if (data_ == nullptr) throw std::bad_alloc();
    }
    size_ = n;
  }
  void release() noexcept {
    if (data_ == nullptr) return;
    if (mapped_)
      munmap(data_, bytes());
    else
      std::free(data_);
    data_ = nullptr;
    size_ = 0;
    mapped_ = false;
  }

  Word* data_ = nullptr;
  std::size_t size_ = 0;
  bool mapped_ = false;
};

}  // namespace mrta::planning
