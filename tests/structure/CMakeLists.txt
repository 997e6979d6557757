# The layers of src/ (docs/design.md): an include that goes up or sideways fails the suite.
add_test(NAME layering.src_follows_the_layers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR}/src)
add_test(NAME layering.check_catches_violations
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_fails_test.sh)
