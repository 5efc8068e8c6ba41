// ChunkedVector (ir/chunked_vector.hpp): every index reaches its element across the small
// doubling chunks and the full-size ones, and no element moves while the list grows.
#include <doctest/doctest.h>

#include <memory>
#include <vector>

#include "ir/chunked_vector.hpp"

using namespace scenec;

template <size_t Bits>
void check_growth(size_t n) {
  ChunkedVector<size_t, Bits> v;
  std::vector<const size_t*> where;
  for (size_t i = 0; i < n; ++i) {
    v.push_back(i * 7 + 1);
    where.push_back(&v.back());
  }
  REQUIRE(v.size() == n);
  size_t wrong = 0, moved = 0;
  for (size_t i = 0; i < n; ++i) {
    wrong += v[i] != i * 7 + 1;
    moved += &v[i] != where[i];
  }
  CHECK(wrong == 0);
  CHECK(moved == 0);
  size_t i = 0, out_of_order = 0;
  for (size_t x : v) out_of_order += x != (i++) * 7 + 1;
  CHECK(i == n);
  CHECK(out_of_order == 0);
}

TEST_CASE("ChunkedVector: indices and addresses across chunk boundaries") {
  // Sizes around each boundary: the first chunk (16), the doubling ones, the full-size ones.
  for (size_t n : {0, 1, 15, 16, 17, 31, 32, 33, 511, 512, 513, 1023, 1024, 1025, 2048, 5000}) {
    CAPTURE(n);
    check_growth<10>(n);
  }
  check_growth<2>(100);  // chunks smaller than the first small chunk: all full-size
  check_growth<4>(100);  // the first chunk is a full-size one
  check_growth<5>(1000);
}

TEST_CASE("ChunkedVector: filter keeps order, and the list grows again after it") {
  ChunkedVector<std::unique_ptr<int>> v;
  for (int i = 0; i < 3000; ++i) v.push_back(std::make_unique<int>(i));
  v.filter([](const std::unique_ptr<int>& p) { return *p % 3 == 0; });
  REQUIRE(v.size() == 1000);
  int wrong = 0;
  for (size_t i = 0; i < v.size(); ++i) wrong += *v[i] != int(i) * 3;
  CHECK(wrong == 0);
  v.push_back(std::make_unique<int>(-1));
  CHECK(*v.back() == -1);
  CHECK(*v[1000] == -1);
  v.clear();
  CHECK(v.empty());
}
