// A large array whose every element starts as all-zero bytes, taken from calloc: the system
// hands out such memory as untouched zero pages, so an array of a whole frame costs nothing
// until its elements are written, and then only the pages written (by whichever thread writes
// them). A frame's per-pixel records (npr/frame_record.h) are mostly never written: filling
// them up front cost more than the pen-and-ink pass itself.
//
// T must be trivially copyable and trivially destructible, and its all-zero-bytes value must
// mean "nothing recorded" (an aggregate: such objects exist in calloc's memory without being
// constructed).
#ifndef NPR_ZEROED_ARRAY_H
#define NPR_ZEROED_ARRAY_H

#include <cstddef>
#include <cstdlib>
#include <memory>
#include <new>
#include <type_traits>

namespace npr {

template <class T>
class ZeroedArray {
  static_assert(std::is_trivially_copyable_v<T> && std::is_trivially_destructible_v<T>,
                "ZeroedArray holds plain data only");

 public:
  ZeroedArray() = default;
  explicit ZeroedArray(std::size_t n) : data_(n == 0 ? nullptr : static_cast<T*>(std::calloc(n, sizeof(T)))), size_(n) {
    if (n != 0 && !data_) throw std::bad_alloc();
  }
  bool empty() const { return size_ == 0; }
  std::size_t size() const { return size_; }
  T* data() { return data_.get(); }
  const T* data() const { return data_.get(); }
  T& operator[](std::size_t i) { return data_.get()[i]; }
  const T& operator[](std::size_t i) const { return data_.get()[i]; }

 private:
  struct Free {
    void operator()(T* p) const { std::free(p); }
  };
  std::unique_ptr<T, Free> data_;
  std::size_t size_ = 0;
};

}  // namespace npr

#endif
