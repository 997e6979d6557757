# The structure of the tree: the layers of src/ (docs/design.md), where an include that goes up or
# sideways fails the suite, and the format of every C++ source.
add_test(NAME layering.src_follows_the_layers
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.sh ${PROJECT_SOURCE_DIR}/src)
add_test(NAME layering.check_catches_violations
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_layers_fails_test.sh)
# Every C++ source as clang-format writes it (.clang-format): scripts/check-format.sh.
add_test(NAME format.clang_format_clean
         COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/check-format.sh ${PROJECT_SOURCE_DIR})
