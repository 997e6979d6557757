# The command lines' handling of bad input (exit 2, nothing written).
add_test(NAME cli.bad_input
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:soft-contact> $<TARGET_FILE:plate-load>
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
