#pragma once
/// Loops over bodies and pairs: OpenMP with a static schedule when the loop is long enough to pay
/// for a parallel region, a plain loop otherwise (the soft-contact case has two bodies and runs a
/// million steps). Reductions combine per-thread partials in thread order: deterministic for a
/// given thread count.
#include <omp.h>

#include <array>

namespace subgrade {

inline constexpr int kMaxThreads = 256;

/// f(i) for i in [0, n); in parallel only when n >= min_n.
template <class F>
void parallelFor(int n, int threads, int min_n, F&& f) {
  if (threads <= 1 || n < min_n) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
#pragma omp parallel for num_threads(threads) schedule(static)
  for (int i = 0; i < n; ++i) f(i);
}

/// f1(i) for i in [0, n1), then f2(j) for j in [0, n2): one parallel region (each loop split
/// statically, the second started when the first is done everywhere) when n2 >= min_n.
template <class F1, class F2>
void parallelForThen(int n1, int n2, int threads, int min_n, F1&& f1, F2&& f2) {
  if (threads <= 1 || n2 < min_n) {
    for (int i = 0; i < n1; ++i) f1(i);
    for (int j = 0; j < n2; ++j) f2(j);
    return;
  }
#pragma omp parallel num_threads(threads)
  {
#pragma omp for schedule(static)
    for (int i = 0; i < n1; ++i) f1(i);
#pragma omp for schedule(static)
    for (int j = 0; j < n2; ++j) f2(j);
  }
}

/// acc = op(acc, f(i)) over i, starting from init in every thread.
template <class T, class F, class Op>
T parallelReduce(int n, int threads, int min_n, T init, F&& f, Op&& op) {
  if (threads <= 1 || n < min_n) {
    T acc = init;
    for (int i = 0; i < n; ++i) acc = op(acc, f(i));
    return acc;
  }
  std::array<T, kMaxThreads> partial;
  partial.fill(init);
  int used = 1;
#pragma omp parallel num_threads(threads)
  {
    T acc = init;
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) acc = op(acc, f(i));
    partial[omp_get_thread_num()] = acc;
#pragma omp single
    used = omp_get_num_threads();
  }
  T acc = init;
  for (int t = 0; t < used; ++t) acc = op(acc, partial[t]);
  return acc;
}

}  // namespace subgrade
