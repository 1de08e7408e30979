// taut_bench's main: the heap set up as the taut CLI sets it (apps/taut/main.cpp), so that the
// figures are those of the program users run. Without it each solve's large buffers are mapped
// and unmapped anew, and where page faults are dear (a paravirtualized machine) the trefoil
// inflation takes 2.6 times as long.

#include <benchmark/benchmark.h>
#include <malloc.h>

int main(int argc, char** argv) {
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
