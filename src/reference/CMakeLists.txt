# Reference solutions: independent of rheology and world on purpose (links only core and Boost).
add_library(subgrade_reference STATIC
  soft_contact_reference.cpp
  rotational_soft_contact_reference.cpp
)
target_link_libraries(subgrade_reference PUBLIC subgrade_core PRIVATE Boost::headers)
subgrade_warnings(subgrade_reference)
