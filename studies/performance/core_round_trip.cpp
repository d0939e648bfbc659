// The round trip of one cache line between two cores: thread A writes a flag, thread B sees it and
// answers, A sees the answer. Printed by thread_scaling.sh beside the 2-thread ratio, because the
// threads of a step exchange the particles at their blocks' borders (and meet at barriers) every
// step, so their scaling depends on this latency, while two independent copies (the script's
// "ceiling") do not. On a virtual machine the host may place the two virtual cores far apart.
//   core_round_trip [CORE_A] [CORE_B]     defaults: 0 1; prints the median of 5 runs in ns
#include <pthread.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <thread>
#include <vector>

namespace {

void pin_to(int core) {
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(core, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

// Mean round trip over n exchanges, in ns.
double round_trip(int a, int b, int n) {
  alignas(64) std::atomic<int> flag{0};
  std::thread answer([&] {
    pin_to(b);
    for (int i = 0; i < n; ++i) {
      while (flag.load(std::memory_order_acquire) != 2 * i + 1) {
      }
      flag.store(2 * i + 2, std::memory_order_release);
    }
  });
  pin_to(a);
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) {
    flag.store(2 * i + 1, std::memory_order_release);
    while (flag.load(std::memory_order_acquire) != 2 * i + 2) {
    }
  }
  const auto end = std::chrono::steady_clock::now();
  answer.join();
  return std::chrono::duration<double, std::nano>(end - start).count() / n;
}

}  // namespace

int main(int argc, char** argv) {
  const int a = argc > 1 ? std::atoi(argv[1]) : 0, b = argc > 2 ? std::atoi(argv[2]) : 1;
  std::vector<double> t;
  for (int r = 0; r < 5; ++r) t.push_back(round_trip(a, b, 100000));
  std::sort(t.begin(), t.end());
  std::printf("%.0f\n", t[2]);
}
