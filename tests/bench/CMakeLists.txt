subgrade_test(bench_scene_test
  SOURCES bench_scene_test.cpp
  LIBS subgrade_bench)
