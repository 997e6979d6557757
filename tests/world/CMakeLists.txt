subgrade_test(world_test
  SOURCES world_test.cpp
  LIBS subgrade_world)
