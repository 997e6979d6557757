subgrade_test(reference_test
  SOURCES soft_contact_reference_test.cpp
  LIBS subgrade_reference)
# The rotational soft contact's reference against closed forms.
subgrade_test(rotational_soft_contact_reference_test
  SOURCES rotational_soft_contact_reference_test.cpp
  LIBS subgrade_reference)
