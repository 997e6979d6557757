# cmake --install into a temporary prefix; the installed plate-load run outside the trees and an
# external find_package(subgrade) project built against the prefix (with the sanitizers when the
# installed libraries carry them).
set(subgrade_consumer_flags "")
if(SUBGRADE_SANITIZE)
  set(subgrade_consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME install.prefix_run_and_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER} ${CMAKE_COMMAND} "${subgrade_consumer_flags}"
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(install.prefix_run_and_consumer PROPERTIES TIMEOUT 300)
