# Render: off-screen figures (OSMesa). Being written (issue 3).
add_library(subgrade_render STATIC render_placeholder.cpp)
target_link_libraries(subgrade_render PUBLIC subgrade_core)
