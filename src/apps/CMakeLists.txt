# Thin main()s.
add_executable(render-figures render_figures_main.cpp)
target_link_libraries(render-figures PRIVATE subgrade_render)
subgrade_warnings(render-figures)
set_target_properties(render-figures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
