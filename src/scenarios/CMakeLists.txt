# Scenario builders shared by the apps and the tests.
add_library(subgrade_scenarios STATIC
  packing.cpp
)
target_link_libraries(subgrade_scenarios PUBLIC subgrade_core)
subgrade_warnings(subgrade_scenarios)
