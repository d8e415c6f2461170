# A downstream project: proves that an installed cgrasp is usable through
# find_package(cgrasp) and its exported targets alone.
cmake_minimum_required(VERSION 3.16)
project(cgrasp_consumer LANGUAGES CXX)
find_package(cgrasp 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE cgrasp::cgrasp)
