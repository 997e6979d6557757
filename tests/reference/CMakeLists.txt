subgrade_test(reference_test
  SOURCES soft_contact_reference_test.cpp
  LIBS subgrade_reference)
