# The Python module's pytest suites, with PYTHONPATH on the build tree's package. Skipped (not
# failed) when the module is not built: no Python 3 with numpy, or no pybind11, at configure time.
if(NOT TARGET _subgrade)
  message(STATUS "subgrade: Python tests skipped (the module _subgrade is not built)")
  return()
endif()
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import pytest, scipy, matplotlib"
                RESULT_VARIABLE subgrade_py_test_deps OUTPUT_QUIET ERROR_QUIET)
if(NOT subgrade_py_test_deps EQUAL 0)
  message(STATUS "subgrade: Python tests skipped (${Python3_EXECUTABLE} lacks pytest, scipy or matplotlib)")
  return()
endif()
set(subgrade_py_env
  PYTHONPATH=${SUBGRADE_PYTHON_DIR}
  SUBGRADE_BUILD_DIR=${PROJECT_BINARY_DIR}
  SUBGRADE_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  SUBGRADE_PYTHON_INSTALL_DIR=${SUBGRADE_PYTHON_INSTALL_DIR}
  SUBGRADE_SOFT_CONTACT=$<TARGET_FILE:soft-contact>
  MPLBACKEND=Agg
  PYTHONDONTWRITEBYTECODE=1)
# subgrade_pytest(NAME FILE): one pytest file as one ctest.
function(subgrade_pytest name file)
  add_test(NAME ${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/${file}
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(${name} PROPERTIES ENVIRONMENT "${subgrade_py_env}" TIMEOUT 300)
endfunction()
subgrade_pytest(python.burgers test_burgers.py)
subgrade_pytest(python.errors test_errors.py)
subgrade_pytest(python.soft_contact test_soft_contact.py)
subgrade_pytest(python.fit_zener test_fit_zener.py)
subgrade_pytest(python.install test_install.py)
# The tiny preset from the CLI (fixture) and from Python through examples/tiny_plate.py: equal.
add_test(NAME python.tiny_cli
         COMMAND bash -c "rm -rf \"$1\" && \"$0\" --preset tiny --no-render --out \"$1\""
                 $<TARGET_FILE:plate-load> ${PROJECT_BINARY_DIR}/python-tests/tiny-cli
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(python.tiny_cli PROPERTIES FIXTURES_SETUP python_tiny_cli TIMEOUT 300)
subgrade_pytest(python.tiny_plate test_tiny_plate.py)
set_tests_properties(python.tiny_plate PROPERTIES FIXTURES_REQUIRED python_tiny_cli
  ENVIRONMENT "${subgrade_py_env};SUBGRADE_TINY_CLI=${PROJECT_BINARY_DIR}/python-tests/tiny-cli")
# Ctrl-C: a real SIGINT and an exception in the progress callable stop a run with a checkpoint.
subgrade_pytest(python.interrupt test_interrupt.py)
