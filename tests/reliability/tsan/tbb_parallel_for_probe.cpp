// Not built by CMake. Build and run (see results/reliability.md):
//   clang++ -std=c++20 -O1 -g -fsanitize=thread tbb_parallel_for_probe.cpp -ltbb && ./a.out
// Does TSan see oneTBB's synchronisation? Each parallel_for writes its own
// slots, then the caller reads them: race-free by TBB's contract.
#include <tbb/parallel_for.h>
#include <cstdio>
#include <vector>
int main() {
  std::vector<double> v(100000, 0.0);
  for (int rep = 0; rep < 20; ++rep) {
    tbb::parallel_for(std::size_t{0}, v.size(), [&](std::size_t i) { v[i] += 1.0 * i; });
    double s = 0;
    for (double x : v) s += x;
    std::printf("%g\n", s);
  }
}
