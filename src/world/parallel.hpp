#pragma once
/// Loops over bodies and pairs: OpenMP with a static schedule when the loop is long enough to pay
/// for a parallel region, a plain loop otherwise (the soft-contact case has two bodies and runs a
/// million steps). Reductions combine per-thread partials in thread order: deterministic for a
/// given thread count.
#include <omp.h>

#include <array>

namespace subgrade::world {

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

}  // namespace subgrade::world
