# A downstream project that uses an installed meshinv through find_package.
cmake_minimum_required(VERSION 3.25)
project(meshinv_consumer LANGUAGES CXX)
find_package(meshinv 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE meshinv::core)
