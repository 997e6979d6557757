# The peer benchmark's scene (`plate-load bench`): a packing settling in a box. Not part of the
# production scenarios; built on them.
add_library(subgrade_bench STATIC bench_scene.cpp)
target_link_libraries(subgrade_bench PUBLIC subgrade_world PRIVATE subgrade_scenarios subgrade_io)
subgrade_warnings(subgrade_bench)
