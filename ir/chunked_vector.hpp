// A growable array that never moves its elements: chunks, appended as needed.
// For the scene's big entity lists (100k shapes): a std::vector doubles its capacity and
// copies everything when it grows, so at that moment it holds twice the list and up to
// half of it is slack; this holds the list plus at most one partly filled chunk.
// The first chunks are small and double (16, 16, 32, ... up to 2^ChunkBits elements, then
// every chunk is that size): a streamed window or a small scene holds a few shapes, and a
// first chunk of 1024 shapes was a quarter of each streamed window's time (perf, fuzz_stream).
#pragma once
#include <bit>
#include <cstddef>
#include <iterator>
#include <vector>

namespace scenec {

template <class T, size_t ChunkBits = 10>
class ChunkedVector {
  static constexpr size_t kChunk = size_t(1) << ChunkBits;
  static constexpr size_t kFirstBits = ChunkBits < 4 ? ChunkBits : 4;
  static constexpr size_t kFirst = size_t(1) << kFirstBits;
  // Chunks before the first full-size one: [0, kFirst), then [2^b, 2^(b+1)) for each b
  // from kFirstBits to ChunkBits - 1.
  static constexpr size_t kSmall = ChunkBits - kFirstBits + 1;

  static size_t capacity_of(size_t chunk) {
    if (chunk == 0) return kFirst;
    return chunk < kSmall ? size_t(1) << (chunk + kFirstBits - 1) : kChunk;
  }
  struct Place {
    size_t chunk, offset;
  };
  static Place place(size_t i) {
    if (i >= kChunk) return {kSmall + (i >> ChunkBits) - 1, i & (kChunk - 1)};
    if (i < kFirst) return {0, i};
    const size_t b = size_t(std::bit_width(i)) - 1;  // i is in [2^b, 2^(b+1))
    return {b - kFirstBits + 1, i - (size_t(1) << b)};
  }

 public:
  template <bool Const>
  class Iter {
   public:
    using iterator_category = std::random_access_iterator_tag;
    using value_type = T;
    using difference_type = std::ptrdiff_t;
    using pointer = std::conditional_t<Const, const T*, T*>;
    using reference = std::conditional_t<Const, const T&, T&>;
    using Owner = std::conditional_t<Const, const ChunkedVector, ChunkedVector>;

    Iter() = default;
    Iter(Owner* v, size_t i) : v_(v), i_(i) {}
    reference operator*() const { return (*v_)[i_]; }
    pointer operator->() const { return &(*v_)[i_]; }
    reference operator[](difference_type n) const { return (*v_)[size_t(difference_type(i_) + n)]; }
    Iter& operator++() { ++i_; return *this; }
    Iter operator++(int) { Iter t = *this; ++i_; return t; }
    Iter& operator--() { --i_; return *this; }
    Iter operator--(int) { Iter t = *this; --i_; return t; }
    Iter& operator+=(difference_type n) { i_ = size_t(difference_type(i_) + n); return *this; }
    Iter& operator-=(difference_type n) { i_ = size_t(difference_type(i_) - n); return *this; }
    friend Iter operator+(Iter a, difference_type n) { return a += n; }
    friend Iter operator+(difference_type n, Iter a) { return a += n; }
    friend Iter operator-(Iter a, difference_type n) { return a -= n; }
    friend difference_type operator-(const Iter& a, const Iter& b) { return difference_type(a.i_) - difference_type(b.i_); }
    friend bool operator==(const Iter& a, const Iter& b) { return a.i_ == b.i_; }
    friend auto operator<=>(const Iter& a, const Iter& b) { return a.i_ <=> b.i_; }

   private:
    Owner* v_ = nullptr;
    size_t i_ = 0;
  };
  using iterator = Iter<false>;
  using const_iterator = Iter<true>;
  using value_type = T;

  size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T& operator[](size_t i) {
    const Place p = place(i);
    return chunks_[p.chunk][p.offset];
  }
  const T& operator[](size_t i) const {
    const Place p = place(i);
    return chunks_[p.chunk][p.offset];
  }
  T& back() { return (*this)[size_ - 1]; }
  const T& back() const { return (*this)[size_ - 1]; }
  iterator begin() { return {this, 0}; }
  iterator end() { return {this, size_}; }
  const_iterator begin() const { return {this, 0}; }
  const_iterator end() const { return {this, size_}; }

  void push_back(T v) {
    if (chunks_.empty() || chunks_.back().size() == capacity_of(chunks_.size() - 1)) {
      chunks_.emplace_back();
      chunks_.back().reserve(capacity_of(chunks_.size() - 1));  // never reallocated again: elements stay put
    }
    chunks_.back().push_back(std::move(v));
    ++size_;
  }
  void clear() {
    chunks_.clear();
    size_ = 0;
  }
  // Keeps the elements for which `keep(element)` is true, in order.
  template <class Keep>
  void filter(Keep&& keep) {
    ChunkedVector out;
    for (auto& x : *this)
      if (keep(x)) out.push_back(std::move(x));
    *this = std::move(out);
  }

 private:
  std::vector<std::vector<T>> chunks_;
  size_t size_ = 0;
};

}  // namespace scenec
