find_package(benchmark REQUIRED)

add_executable(geometry_bench geometry_bench.cpp)
meshinv_target_warnings(geometry_bench)
target_link_libraries(geometry_bench PRIVATE meshinv::geometry benchmark::benchmark)
