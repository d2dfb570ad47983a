// coopnav/shared/fixed_vector.hpp — a vector whose capacity N is fixed at
// compile time: the elements live inside the object (std::array<T, N>), a
// push past N is refused and reported, never a heap allocation. The model is
// ETL's etl::vector; this is the project's one "array plus a count".
//
// Firmware and host: no heap, no exceptions, no RTTI. Every operation is
// O(1) but insert and erase (O(n)) and clear/resize (O(1): elements past the size are
// left as they are, not destroyed: T must be trivially destructible).
// Real-time safe. Not thread-safe (one owner).
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>

namespace coopnav {

template <typename T, std::size_t N>
class FixedVector {
  static_assert(std::is_trivially_destructible_v<T>, "FixedVector holds plain values");

 public:
  using value_type = T;
  using iterator = T*;
  using const_iterator = const T*;

  static constexpr std::size_t capacity() noexcept { return N; }
  constexpr std::size_t size() const noexcept { return size_; }
  constexpr bool empty() const noexcept { return size_ == 0; }
  constexpr bool full() const noexcept { return size_ == N; }

  // Appends `value`; false (and nothing changes) when full.
  constexpr bool push_back(const T& value) noexcept {
    if (size_ == N) return false;
    items_[size_++] = value;
    return true;
  }
  constexpr void pop_back() noexcept {
    if (size_ > 0) --size_;
  }
  constexpr void clear() noexcept { size_ = 0; }
  // Shrinks to `n` elements (n >= size(): no change).
  constexpr void truncate(std::size_t n) noexcept {
    if (n < size_) size_ = n;
  }
  // Inserts `value` before element i (i <= size()), keeping the order of the
  // rest; false (and nothing changes) when full or i > size(). O(n).
  constexpr bool insert(std::size_t i, const T& value) noexcept {
    if (size_ == N || i > size_) return false;
    for (std::size_t k = size_; k > i; --k) items_[k] = items_[k - 1];
    items_[i] = value;
    ++size_;
    return true;
  }
  // Removes element i (i < size()), keeping the order of the rest.
  constexpr void erase(std::size_t i) noexcept {
    if (i >= size_) return;
    for (std::size_t k = i + 1; k < size_; ++k) items_[k - 1] = items_[k];
    --size_;
  }

  // Element access for i < size() (not checked, as std::vector's operator[]).
  constexpr T& operator[](std::size_t i) noexcept { return items_[i]; }
  constexpr const T& operator[](std::size_t i) const noexcept { return items_[i]; }
  constexpr T& back() noexcept { return items_[size_ - 1]; }
  constexpr const T& back() const noexcept { return items_[size_ - 1]; }
  constexpr T* data() noexcept { return items_.data(); }
  constexpr const T* data() const noexcept { return items_.data(); }

  constexpr iterator begin() noexcept { return items_.data(); }
  constexpr iterator end() noexcept { return items_.data() + size_; }
  constexpr const_iterator begin() const noexcept { return items_.data(); }
  constexpr const_iterator end() const noexcept { return items_.data() + size_; }

 private:
  std::array<T, N> items_{};
  std::size_t size_ = 0;
};

}  // namespace coopnav
