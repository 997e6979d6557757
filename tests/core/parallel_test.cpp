#include "core/parallel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/aligned.hpp"
#include "core/sphere.hpp"

namespace {

TEST(ParallelFor, VisitsEveryIndexOnceSeriallyAndInParallel) {
  for (int threads : {1, 2, 3}) {
    for (int min_n : {1, 1 << 30}) {  // parallel, and below the threshold (serial)
      std::vector<int> hits(10007, 0);
      subgrade::parallelFor(static_cast<int>(hits.size()), threads, min_n,
                            [&](int i) { ++hits[i]; });
      for (int h : hits) ASSERT_EQ(h, 1) << "threads " << threads << ", min_n " << min_n;
    }
  }
}

TEST(ParallelForThen, RunsTheSecondLoopAfterTheWholeFirst) {
  const int n = 9001;
  std::vector<int> a(n, 0), b(n, 0);
  subgrade::parallelForThen(
      n, n, 2, 1, [&](int i) { a[i] = i; },
      [&](int j) { b[j] = a[n - 1 - j] + 1; });  // reads another thread's part of a
  for (int j = 0; j < n; ++j) ASSERT_EQ(b[j], n - j) << j;
}

TEST(CacheAligned, ArraysStartOnACacheLine) {
  for (int n : {1, 3, 100, 1000}) {
    std::vector<double, subgrade::CacheAligned<double>> v(n);
    EXPECT_EQ(reinterpret_cast<std::uintptr_t>(v.data()) % 64, 0u) << n;
  }
}

TEST(SphereVolume, IsFourThirdsPiRCubed) {
  EXPECT_DOUBLE_EQ(subgrade::sphereVolume(1.0), 4.0 / 3.0 * std::numbers::pi);
  EXPECT_NEAR(subgrade::sphereVolume(0.01), 4.18879e-6, 1e-11);  // 1 cm: 4.18879 cm^3
}

}  // namespace
