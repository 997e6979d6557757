add_library(subgrade_core STATIC
  error.cpp
  mesh.cpp
  version.cpp
)
target_include_directories(subgrade_core PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(subgrade_core PUBLIC Eigen3::Eigen)
subgrade_warnings(subgrade_core)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS SUBGRADE_VERSION="${PROJECT_VERSION}")

# Header-only loops over bodies and pairs (core/parallel.hpp): OpenMP, for the layers that run them.
add_library(subgrade_parallel INTERFACE)
target_link_libraries(subgrade_parallel INTERFACE subgrade_core OpenMP::OpenMP_CXX)
