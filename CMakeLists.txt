cmake_minimum_required(VERSION 3.25)
project(subgrade VERSION 0.4.0 DESCRIPTION "DEM granular layers on a viscoelastic (Burgers) foundation" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SUBGRADE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SUBGRADE_BUILD_TESTS "Build the GoogleTest checks" ON)
option(SUBGRADE_BUILD_BENCH "Build the Google Benchmark programs" ON)

if(SUBGRADE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# --- Dependencies: Debian 12 packages only (scripts/install-deps.sh installs them) ---
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet-float64)   # brings BT_USE_DOUBLE_PRECISION
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(GLU REQUIRED IMPORTED_TARGET glu)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)                 # header-only: Boost.Odeint
find_package(assimp REQUIRED)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)                    # the two plate-load scenarios side by side

# Warnings for our own targets only (dependency headers come in as SYSTEM through imported targets).
function(subgrade_warnings tgt)
  target_compile_options(${tgt} PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wno-sign-conversion -Wshadow=local
    -Wno-restrict)  # GCC 12 false positives inside std::string (GCC bug 105329)
endfunction()

include(GNUInstallDirs)  # before src/core: its data-folder paths
set(CMAKE_POSITION_INDEPENDENT_CODE ON)  # the static libraries are linked into the Python module too

add_subdirectory(src/core)
add_subdirectory(src/rheology)
add_subdirectory(src/reference)
add_subdirectory(src/world)
add_subdirectory(src/io)
add_subdirectory(src/scenarios)
add_subdirectory(src/bench)
add_subdirectory(src/render)
add_subdirectory(src/apps)
include(cmake/subgrade_install.cmake)

# The Python module `subgrade` (python/), when an interpreter with numpy and pybind11 are found.
# The first python3 in PATH may be one without numpy (pyenv, a bare virtualenv): then the system's
# interpreter is taken when it has numpy, so that a fresh Debian with python3-numpy builds the module.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  find_program(subgrade_path_python3 NAMES python3 NO_CACHE)
  if(subgrade_path_python3)
    execute_process(COMMAND ${subgrade_path_python3} -c "import numpy"
                    RESULT_VARIABLE subgrade_path_numpy OUTPUT_QUIET ERROR_QUIET)
    if(NOT subgrade_path_numpy EQUAL 0)
      execute_process(COMMAND /usr/bin/python3 -c "import numpy"
                      RESULT_VARIABLE subgrade_system_numpy OUTPUT_QUIET ERROR_QUIET)
      if(subgrade_system_numpy EQUAL 0)
        message(STATUS "subgrade: ${subgrade_path_python3} has no numpy; the module is built for /usr/bin/python3")
        set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
      endif()
    endif()
  endif()
endif()
find_package(Python3 3.9 COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG)
endif()
include(CMakeDependentOption)
cmake_dependent_option(SUBGRADE_PYTHON "Build the Python module subgrade (pybind11)" ON
  "Python3_FOUND;pybind11_FOUND" OFF)
if(SUBGRADE_PYTHON)
  add_subdirectory(python)
else()
  message(STATUS "subgrade: Python 3 (with numpy) or pybind11 not found: no Python module, its tests skipped")
endif()

if(SUBGRADE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  # subgrade_test(NAME SOURCES... LIBS ...): one gtest executable, its tests discovered by ctest.
  function(subgrade_test name)
    cmake_parse_arguments(T "" "" "SOURCES;LIBS" ${ARGN})
    add_executable(${name} ${T_SOURCES})
    target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main)
    subgrade_warnings(${name})
    target_compile_definitions(${name} PRIVATE SUBGRADE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               SUBGRADE_BINARY_DIR="${PROJECT_BINARY_DIR}")
    gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  endfunction()
  add_subdirectory(tests)
endif()

if(SUBGRADE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
