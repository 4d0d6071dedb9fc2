#include "core/banks/zeroed_array.h"

#include <sys/mman.h>
#include <unistd.h>

#include <new>
#include <utility>
#include <vector>

namespace horde {

template <class T>
ZeroedArray<T>::ZeroedArray(std::size_t size) : size_(size) {
  if (size == 0) return;
  void* p = mmap(nullptr, size * sizeof(T), PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  data_ = static_cast<T*>(p);
}

template <class T>
ZeroedArray<T>::~ZeroedArray() {
  if (data_ && owns_) munmap(data_, size_ * sizeof(T));
}

template <class T>
ZeroedArray<T>::ZeroedArray(ZeroedArray&& other) noexcept
    : data_(std::exchange(other.data_, nullptr)), size_(std::exchange(other.size_, 0)), owns_(std::exchange(other.owns_, true)) {}

template <class T>
ZeroedArray<T>& ZeroedArray<T>::operator=(ZeroedArray&& other) noexcept {
  if (this != &other) {
    if (data_ && owns_) munmap(data_, size_ * sizeof(T));
    data_ = std::exchange(other.data_, nullptr);
    size_ = std::exchange(other.size_, 0);
    owns_ = std::exchange(other.owns_, true);
  }
  return *this;
}

template <class T>
std::size_t ZeroedArray<T>::resident_bytes() const {
  if (!data_) return 0;
  const std::size_t page = static_cast<std::size_t>(sysconf(_SC_PAGESIZE));
  const std::size_t bytes = size_ * sizeof(T);
  std::vector<unsigned char> in_core((bytes + page - 1) / page);
  if (mincore(data_, bytes, in_core.data()) != 0) return 0;
  std::size_t pages = 0;
  for (unsigned char c : in_core) pages += c & 1u;
  return pages * page;
}

template class ZeroedArray<float>;
template class ZeroedArray<double>;

}  // namespace horde
