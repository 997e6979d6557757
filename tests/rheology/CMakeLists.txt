subgrade_test(rheology_test
  SOURCES burgers_test.cpp linear_contact_test.cpp hertz_mindlin_test.cpp
  LIBS subgrade_rheology)
subgrade_test(kelvin_chain_test
  SOURCES kelvin_chain_test.cpp
  LIBS subgrade_rheology)
subgrade_test(creep_fit_test
  SOURCES creep_fit_test.cpp
  LIBS subgrade_rheology)
subgrade_test(creep_history_test
  SOURCES creep_history_test.cpp
  LIBS subgrade_rheology)
