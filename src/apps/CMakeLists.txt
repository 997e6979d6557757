# Thin main()s.
add_executable(render-figures render_figures_main.cpp)
target_link_libraries(render-figures PRIVATE subgrade_render CLI11::CLI11)
subgrade_warnings(render-figures)
set_target_properties(render-figures PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
add_executable(make-packing make_packing_main.cpp)
target_link_libraries(make-packing PRIVATE subgrade_scenarios CLI11::CLI11)
subgrade_warnings(make-packing)
set_target_properties(make-packing PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(soft-contact soft_contact_main.cpp)
target_link_libraries(soft-contact PRIVATE subgrade_scenarios subgrade_io CLI11::CLI11)
target_link_libraries(soft-contact PRIVATE subgrade_render)  # --rotational's figure
subgrade_warnings(soft-contact)
set_target_properties(soft-contact PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(plate-load plate_load_main.cpp sweep_command.cpp sweep_process.cpp)
target_link_libraries(plate-load PRIVATE subgrade_sweep subgrade_bench subgrade_scenarios subgrade_io subgrade_render CLI11::CLI11)
subgrade_warnings(plate-load)
set_target_properties(plate-load PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

add_executable(fit-foundation fit_foundation_main.cpp)
target_link_libraries(fit-foundation PRIVATE subgrade_rheology subgrade_io subgrade_render CLI11::CLI11)
subgrade_warnings(fit-foundation)
set_target_properties(fit-foundation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
