# Scenario builders shared by the apps and the tests.
add_library(subgrade_scenarios STATIC
  packing.cpp
  soft_contact.cpp
)
target_link_libraries(subgrade_scenarios PUBLIC subgrade_core subgrade_world subgrade_reference)
subgrade_warnings(subgrade_scenarios)
