// A table's sum, compiled by GCC for the Pentium: `start` calls the function, so that
// `p5sim analyze` times its loop.
// RUN: analyze --perfect-dcache
// CHECK: summary.iterations == 64
// CHECK: summary.ticks_per_iteration == 3 +- 0.01
int table[64];
int result;

__attribute__((noinline)) int sum(const int *a, int n) {
  int s = 0;
  for (int i = 0; i < n; ++i) s += a[i];
  return s;
}

void start(void) { result = sum(table, 64); }
