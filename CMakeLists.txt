cmake_minimum_required(VERSION 3.25)
project(forager VERSION 0.1.0 LANGUAGES CXX)

# Boost 1.74's MSM does not compile as C++20: C++17 everywhere.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Every program lands in the build folder itself: build/release/forager.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})

include(cmake/warnings.cmake)

find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)

add_subdirectory(src)
add_subdirectory(statecharts)
add_subdirectory(verify)
add_subdirectory(sim)

add_subdirectory(bench)

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
