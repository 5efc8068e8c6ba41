// A thread that is joined when it goes out of scope, and whose exception reaches the thread
// that joins it. A joinable std::thread's destructor ends the program, so an exception on the
// joining thread (say std::bad_alloc while the helper runs) would abort instead of unwinding,
// and an exception on the helper ends the program at once: either way the temporary output
// files would stay behind. With this, the exception reaches main, which reports it.
#pragma once
#include <exception>
#include <thread>
#include <utility>

namespace scenec {

class JoiningThread {
 public:
  template <class F>
  explicit JoiningThread(F&& f)
      : thread_([this, f = std::forward<F>(f)]() mutable {
          try {
            f();
          } catch (...) {
            error_ = std::current_exception();
          }
        }) {}
  ~JoiningThread() {
    if (thread_.joinable()) thread_.join();
  }
  JoiningThread(const JoiningThread&) = delete;
  JoiningThread& operator=(const JoiningThread&) = delete;

  // Waits for the thread; throws what its function threw, if anything.
  void join() {
    thread_.join();
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
  }

 private:
  std::exception_ptr error_;  // before thread_: it exists before the thread starts
  std::thread thread_;
};

}  // namespace scenec
