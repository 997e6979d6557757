# Rheology: the Burgers element and contact laws as pure functions. Links no Bullet.
add_library(subgrade_rheology STATIC
  burgers.cpp
  kelvin_chain.cpp
  creep_fit.cpp
  linear_contact.cpp
  hertz_mindlin.cpp
)
target_link_libraries(subgrade_rheology PUBLIC subgrade_core)
subgrade_warnings(subgrade_rheology)
