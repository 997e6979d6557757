# cmake --install: the executables, their data files, the libraries with their headers, the
# licence and citation, and a CMake package for find_package(subgrade). Included by the top-level
# CMakeLists.txt after every target is defined.
include(CMakePackageConfigHelpers)

# Libraries as subgrade::NAME (subgrade_world -> subgrade::world), also in the build tree.
set(subgrade_libraries core parallel rheology reference world io din18134 scenarios sweep bench render)
foreach(lib IN LISTS subgrade_libraries)
  set_target_properties(subgrade_${lib} PROPERTIES EXPORT_NAME ${lib})
  add_library(subgrade::${lib} ALIAS subgrade_${lib})
  list(APPEND subgrade_library_targets subgrade_${lib})
endforeach()

install(TARGETS plate-load soft-contact make-packing render-figures fit-foundation
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS ${subgrade_library_targets} EXPORT subgradeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})  # include/subgrade: subgrade::core carries it

# Headers keep their src/ layout under include/subgrade/: they include each other as
# "world/dem_world.hpp", so a consumer writes the same includes as the project. The apps' headers
# belong to the executables, not to a library.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/src/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/subgrade
        FILES_MATCHING PATTERN "*.hpp"
        PATTERN "apps" EXCLUDE)

# Data: share/subgrade/assets/... mirrors the source tree, so that a preset's relative paths
# ("assets/plate.obj") resolve the same way in both (core/data_files.hpp). The benchmark packings
# (assets/bench/) are inputs of the bench/ programs, which are not installed.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/subgrade/assets
        PATTERN "bench" EXCLUDE)
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE ${PROJECT_SOURCE_DIR}/README.md
              ${PROJECT_SOURCE_DIR}/CITATION.cff ${PROJECT_SOURCE_DIR}/CHANGELOG.md
        DESTINATION ${CMAKE_INSTALL_DOCDIR})

set(subgrade_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/subgrade)
install(EXPORT subgradeTargets NAMESPACE subgrade:: DESTINATION ${subgrade_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/subgradeConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/subgradeConfig.cmake
                              INSTALL_DESTINATION ${subgrade_cmake_dir}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
# Before 1.0 a minor version may break the API: only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/subgradeConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/subgradeConfig.cmake ${PROJECT_BINARY_DIR}/subgradeConfigVersion.cmake
        DESTINATION ${subgrade_cmake_dir})
