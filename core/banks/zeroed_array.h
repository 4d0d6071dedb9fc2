// A large zero-initialised array whose untouched pages cost no memory: it is mapped
// anonymously (mmap, MAP_NORESERVE), so a 10^6-row weight matrix of 1000 demons reserves
// 4 GB of address space but only the rows that features ever touch become resident.
// std::vector would write every element at construction and make all of it resident.
// A view (view_of) uses another array's memory without owning it: parameter sharing, where
// several banks update one weight matrix (prediction_bank.h); the owner must outlive it.
#pragma once

#include <cstddef>

namespace horde {

template <class T>
class ZeroedArray {
 public:
  ZeroedArray() = default;
  explicit ZeroedArray(std::size_t size);  // size elements, all zero; throws std::bad_alloc if not mappable
  ~ZeroedArray();
  ZeroedArray(ZeroedArray&& other) noexcept;
  ZeroedArray& operator=(ZeroedArray&& other) noexcept;
  ZeroedArray(const ZeroedArray&) = delete;
  ZeroedArray& operator=(const ZeroedArray&) = delete;
  // A non-owning array over owner's memory (same data, same size); destroying it unmaps nothing.
  static ZeroedArray view_of(ZeroedArray& owner) noexcept {
    ZeroedArray v;
    v.data_ = owner.data_;
    v.size_ = owner.size_;
    v.owns_ = false;
    return v;
  }
  bool is_view() const noexcept { return !owns_; }  // made by view_of

  T* data() noexcept { return data_; }
  const T* data() const noexcept { return data_; }
  std::size_t size() const noexcept { return size_; }
  T& operator[](std::size_t i) noexcept { return data_[i]; }
  const T& operator[](std::size_t i) const noexcept { return data_[i]; }
  std::size_t resident_bytes() const;  // bytes of this array backed by physical memory now (mincore)

 private:
  T* data_ = nullptr;     // mapped memory, or nullptr when empty
  std::size_t size_ = 0;  // elements
  bool owns_ = true;      // false for a view: the memory is another array's
};

extern template class ZeroedArray<float>;
extern template class ZeroedArray<double>;

}  // namespace horde
