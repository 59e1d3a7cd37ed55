// The rounding discipline across threads. The floating-point environment is per thread and TBB
// runs tasks with the settings captured when the arena was set up, so every task must construct
// its own RoundingScope. Checked here:
//  * every oracle check of the core (interval, elementary, decimal, dual) run on TBB worker
//    threads (more threads than cores), each task with its own scope, is clean and reproduces
//    bit for bit the results computed on the main thread;
//  * a task without a scope gets RoundingError (never a silently wrong bound), also when it is
//    not caught inside the task;
//  * scopes restore the caller's mode: nested, around library calls, on unwinding, on workers;
//  * flush-to-zero / denormals-are-zero are refused even inside a scope.
#include <gtest/gtest.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "oracle.hpp"

namespace oracle {
namespace {

constexpr int kThreads = 4;  // more than the 2 cores of the reference machine

class ThreadLog {
 public:
  void seen() {
    std::lock_guard<std::mutex> lock(m_);
    ids_.insert(std::this_thread::get_id());
  }
  std::size_t distinct() {
    std::lock_guard<std::mutex> lock(m_);
    return ids_.size();
  }

 private:
  std::mutex m_;
  std::set<std::thread::id> ids_;
};

std::vector<NamedCheck> all_checks() {
  std::vector<NamedCheck> all;
  for (auto part : {interval_checks(), elementary_checks(), decimal_checks(), dual_checks()})
    all.insert(all.end(), part.begin(), part.end());
  return all;
}

TEST(RoundingThreads, OracleChecksOnWorkerThreads) {
  ASSERT_TRUE(mpfr_buildopt_tls_p()) << "MPFR is not thread-safe on this system";
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, kThreads);
  tbb::task_arena workers(kThreads), main_thread_only(1);
  ThreadLog log;
  std::atomic<int> bad_environment{0};
  constexpr std::size_t kCasesPerCheck = 10000, kChunk = 500;
  for (const NamedCheck& c : all_checks()) {
    const std::uint64_t seed = mix_seed(0x5001, std::hash<std::string>{}(c.name));
    const auto task = [&](Gen& g, std::size_t n, Stats& s) {
      log.seen();
      // Inside run_chunks' per-task scope: upward, no FTZ/DAZ, whatever thread this is.
      if (!fbv::upward_rounding_in_force()) ++bad_environment;
      c.run(g, n, s);
    };
    const Stats threaded = workers.execute([&] { return run_chunks(seed, kCasesPerCheck, task, kChunk); });
    const Stats serial =
        main_thread_only.execute([&] { return run_chunks(seed, kCasesPerCheck, c.run, kChunk); });
    expect_clean((std::string(c.name) + " on workers").c_str(), threaded, kCasesPerCheck);
    EXPECT_EQ(threaded.digest, serial.digest) << c.name << ": results differ between threads";
    EXPECT_EQ(threaded.cases, serial.cases) << c.name;
  }
  EXPECT_EQ(bad_environment, 0);
  EXPECT_GE(log.distinct(), 2u) << "the checks did not run on several threads";
}

TEST(RoundingThreads, WorkerWithoutScopeGetsRoundingError) {
  ASSERT_EQ(std::fegetround(), FE_TONEAREST);
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, kThreads);
  tbb::task_arena arena(kThreads);
  arena.initialize();  // set up from this thread, in round-to-nearest
  ThreadLog log;
  std::atomic<int> tasks{0}, refused{0};
  arena.execute([&] {
    tbb::parallel_for(0, 64, [&](int) {
      log.seen();
      ++tasks;
      try {
        (void)(Interval(1.0) / Interval(3.0));
      } catch (const fbv::RoundingError&) {
        ++refused;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));  // let the workers join in
    });
  });
  EXPECT_EQ(tasks, 64);
  EXPECT_EQ(refused, 64) << "interval work without a RoundingScope ran in a wrong mode";
  EXPECT_GE(log.distinct(), 2u);
  // Uncaught, the error reaches the thread that waits for the tasks.
  EXPECT_THROW(arena.execute([] {
                 tbb::parallel_for(0, 16, [](int) { (void)fbv::sin(Interval(1.0, 2.0)); });
               }),
               fbv::RoundingError);
  // With a scope per task, the same work succeeds everywhere.
  std::atomic<int> ok{0};
  arena.execute([&] {
    tbb::parallel_for(0, 64, [&](int) {
      fbv::RoundingScope scope;
      const Interval t = Interval(1.0) / Interval(3.0);
      if (t.lower() < t.upper()) ++ok;
    });
  });
  EXPECT_EQ(ok, 64);
}

TEST(RoundingThreads, WorkersRestoreTheirMode) {
  tbb::global_control parallelism(tbb::global_control::max_allowed_parallelism, kThreads);
  tbb::task_arena arena(kThreads);
  std::atomic<int> wrong{0};
  arena.execute([&] {
    tbb::parallel_for(0, 256, [&](int i) {
      const int before = std::fegetround();
      {
        fbv::RoundingScope scope;
        if (!fbv::upward_rounding_in_force()) ++wrong;
        (void)fbv::exp(Interval(i * 0.01));  // a libm call inside switches modes and back
        if (!fbv::upward_rounding_in_force()) ++wrong;
      }
      if (std::fegetround() != before) ++wrong;
      try {
        fbv::RoundingScope scope;
        throw std::runtime_error("unwind");
      } catch (const std::runtime_error&) {
      }
      if (std::fegetround() != before) ++wrong;
    });
  });
  EXPECT_EQ(wrong, 0);
  EXPECT_EQ(std::fegetround(), FE_TONEAREST);
}

TEST(RoundingScope, RestoresTheCallersMode) {
  for (int mode : {FE_TONEAREST, FE_DOWNWARD, FE_UPWARD, FE_TOWARDZERO}) {
    ASSERT_EQ(std::fesetround(mode), 0);
    {
      fbv::RoundingScope outer;
      EXPECT_TRUE(fbv::upward_rounding_in_force());
      {
        fbv::RoundingScope inner;
        EXPECT_TRUE(fbv::upward_rounding_in_force());
      }
      EXPECT_TRUE(fbv::upward_rounding_in_force()) << "nested scope did not restore upward";
      {
        fbv::TemporaryRounding other(FE_TONEAREST);
        EXPECT_FALSE(fbv::upward_rounding_in_force());
        EXPECT_THROW((void)(Interval(1.0) + Interval(2.0)), fbv::RoundingError);
        EXPECT_THROW((void)fbv::sqrt(Interval(2.0)), fbv::RoundingError);
        EXPECT_THROW((void)fbv::cos(Interval(2.0)), fbv::RoundingError);
      }
      EXPECT_TRUE(fbv::upward_rounding_in_force());
      (void)fbv::sin(Interval(1.0));  // glibc calls run in round-to-nearest internally
      (void)fbv::log(Interval(3.0));
      (void)Interval::from_decimal("0.1");  // strtod in both directed modes
      EXPECT_TRUE(fbv::upward_rounding_in_force()) << "a core function left another mode";
    }
    EXPECT_EQ(std::fegetround(), mode);
    try {
      fbv::RoundingScope scope;
      throw std::runtime_error("unwind");
    } catch (const std::runtime_error&) {
    }
    EXPECT_EQ(std::fegetround(), mode) << "not restored on unwinding";
    if (mode != FE_UPWARD) {
      EXPECT_THROW((void)(Interval(1.0) * Interval(3.0)), fbv::RoundingError);
    }
  }
  std::fesetround(FE_TONEAREST);
}

TEST(RoundingScope, FlushToZeroAndDenormalsAreZeroAreRefused) {
  fbv::RoundingScope scope;
  const unsigned csr = _mm_getcsr();
  for (unsigned bit : {fbv::mxcsr::kFlushToZero, fbv::mxcsr::kDenormalsAreZero}) {
    bool refused = false;
    _mm_setcsr(csr | bit);
    try {
      (void)(Interval(1.0) / Interval(3.0));
    } catch (const fbv::RoundingError&) {
      refused = true;
    }
    _mm_setcsr(csr);
    EXPECT_TRUE(refused) << "MXCSR bit 0x" << std::hex << bit;
  }
  EXPECT_TRUE(fbv::upward_rounding_in_force());
}

}  // namespace
}  // namespace oracle
