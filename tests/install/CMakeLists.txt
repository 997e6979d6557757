# cmake --install into a temporary prefix; the installed plate-load run outside the trees and an
# external find_package(subgrade) project built against the prefix.
add_test(NAME install.prefix_run_and_consumer
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER}
         WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
set_tests_properties(install.prefix_run_and_consumer PROPERTIES TIMEOUT 300)
