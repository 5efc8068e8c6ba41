// JoiningThread (ir/joining_thread.hpp): what a helper thread throws reaches the thread that
// joins it, and an exception on the joining thread unwinds instead of ending the program.
#include <doctest/doctest.h>

#include <atomic>
#include <memory>
#include <new>
#include <stdexcept>
#include <vector>

#include "ir/joining_thread.hpp"

using namespace scenec;

TEST_CASE("a helper thread's exception is thrown again by join()") {
  JoiningThread t([] { throw std::bad_alloc(); });
  CHECK_THROWS_AS(t.join(), std::bad_alloc);
  JoiningThread quiet([] {});
  CHECK_NOTHROW(quiet.join());
}

TEST_CASE("an exception on the joining thread unwinds through a running helper") {
  std::atomic<bool> finished{false};
  auto run = [&] {
    JoiningThread t([&] { finished = true; });
    throw std::runtime_error("joining thread");  // a std::thread here would call std::terminate
  };
  CHECK_THROWS_AS(run(), std::runtime_error);
  CHECK(finished);  // the destructor waited for the helper
  // A pool: the first failure is thrown, the others are joined by their destructors.
  std::vector<std::unique_ptr<JoiningThread>> pool;
  for (int i = 0; i < 3; ++i) pool.push_back(std::make_unique<JoiningThread>([i] { if (i) throw std::runtime_error("helper"); }));
  CHECK_NOTHROW(pool[0]->join());
  CHECK_THROWS_AS(pool[1]->join(), std::runtime_error);
  pool.clear();
}
