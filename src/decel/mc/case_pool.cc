#include "decel/mc/case_pool.h"

#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <system_error>
#include <thread>

namespace decel::mc {

void RunOrdered(const std::function<bool(uint64_t* c)>& next, const PoolOptions& options,
                const std::function<CaseOutput(int worker, uint64_t c)>& work,
                const std::function<void(uint64_t c, CaseOutput&& output)>& emit) {
  const int threads = std::max(1, options.threads);
  const size_t window = options.window ? options.window : 64 * static_cast<size_t>(threads);
  std::mutex mu;
  std::condition_variable cv;
  size_t next_claim = 0, next_emit = 0;
  bool exhausted = false;
  std::map<size_t, std::pair<uint64_t, CaseOutput>> pending;
  std::exception_ptr error;
  bool stop = false;

  auto fail = [&] {
    if (!error) error = std::current_exception();
    stop = true;
    cv.notify_all();
  };
  auto worker = [&](int id) {
    while (true) {
      size_t seq;
      uint64_t c = 0;
      {
        std::unique_lock<std::mutex> lock(mu);
        cv.wait(lock, [&] { return stop || exhausted || next_claim < next_emit + window; });
        if (stop || exhausted) return;
        try {
          if (!next(&c)) {
            exhausted = true;
            cv.notify_all();
            return;
          }
        } catch (...) {
          fail();
          return;
        }
        seq = next_claim++;
      }
      CaseOutput out;
      try {
        out = work(id, c);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mu);
        fail();
        return;
      }
      std::lock_guard<std::mutex> lock(mu);
      if (stop) return;
      pending.emplace(seq, std::make_pair(c, std::move(out)));
      // Emit every output that is now next in order.
      try {
        for (auto it = pending.begin(); it != pending.end() && it->first == next_emit;
             it = pending.erase(it)) {
          emit(it->second.first, std::move(it->second.second));
          ++next_emit;
        }
      } catch (...) {
        fail();
        return;
      }
      cv.notify_all();
    }
  };
  if (threads == 1) {
    worker(0);
  } else {
    // A thread the system cannot start (its stack does not fit the address space, a process
    // limit) leaves the work to the ones started: the output is the same for any count.
    std::vector<std::thread> pool;
    for (int i = 0; i < threads; ++i) {
      try {
        pool.emplace_back(worker, i);
      } catch (const std::system_error&) {
        break;
      }
    }
    if (pool.empty()) worker(0);
    for (auto& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
}

void RunOrdered(const std::vector<uint64_t>& cases, const PoolOptions& options,
                const std::function<std::string(int worker, uint64_t c)>& work,
                const std::function<void(uint64_t c, std::string&& record)>& emit) {
  size_t i = 0;
  RunOrdered(
      [&](uint64_t* c) {
        if (i >= cases.size()) return false;
        *c = cases[i++];
        return true;
      },
      options,
      [&](int w, uint64_t c) {
        return CaseOutput{work(w, c), {}, {}, {}};
      },
      [&](uint64_t c, CaseOutput&& o) { emit(c, std::move(o.record)); });
}

}  // namespace decel::mc
