add_library(subgrade_core STATIC
  data_files.cpp
  error.cpp
  mesh.cpp
  version.cpp
)
# The headers keep their src/ layout under include/subgrade/ (see cmake/subgrade_install.cmake).
target_include_directories(subgrade_core PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/subgrade>
                                                $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(subgrade_core PUBLIC Eigen3::Eigen)
subgrade_warnings(subgrade_core)
set_source_files_properties(version.cpp PROPERTIES COMPILE_DEFINITIONS SUBGRADE_VERSION="${PROJECT_VERSION}")
# Where findDataFile looks: share/subgrade relative to an installed executable, the configured
# prefix's share/subgrade, the source tree.
file(RELATIVE_PATH subgrade_data_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_DATADIR}/subgrade)
set_source_files_properties(data_files.cpp PROPERTIES COMPILE_DEFINITIONS
  "SUBGRADE_DATA_DIR_FROM_BIN_DIR=\"${subgrade_data_from_bin}\";SUBGRADE_INSTALL_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/subgrade\";SUBGRADE_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

# Header-only loops over bodies and pairs (core/parallel.hpp): OpenMP, for the layers that run them.
add_library(subgrade_parallel INTERFACE)
target_link_libraries(subgrade_parallel INTERFACE subgrade_core OpenMP::OpenMP_CXX)
