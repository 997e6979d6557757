# An external project using an installed subgrade (tests/install/install_test.sh builds it).
cmake_minimum_required(VERSION 3.25)
project(subgrade_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(subgrade 0.4 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE subgrade::world)
