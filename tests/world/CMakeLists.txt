subgrade_test(world_test
  SOURCES world_test.cpp readme_example_test.cpp rolling_test.cpp broadphase_test.cpp candidate_list_test.cpp
    pair_partition_test.cpp critical_time_step_test.cpp
  LIBS subgrade_world)
subgrade_test(rotational_support_test
  SOURCES rotational_support_test.cpp
  LIBS subgrade_world)
subgrade_test(kelvin_chain_support_test
  SOURCES kelvin_chain_support_test.cpp
  LIBS subgrade_world)
