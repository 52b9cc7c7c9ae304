find_package(benchmark REQUIRED)

add_executable(geometry_bench geometry_bench.cpp)
meshinv_target_warnings(geometry_bench)
target_link_libraries(geometry_bench PRIVATE meshinv::geometry benchmark::benchmark)

find_package(embree 3 REQUIRED)
add_executable(render_bench render_bench.cpp)
meshinv_target_warnings(render_bench)
target_link_libraries(render_bench PRIVATE meshinv::core meshinv::test_support benchmark::benchmark embree)

add_executable(loss_bench loss_bench.cpp)
meshinv_target_warnings(loss_bench)
target_link_libraries(loss_bench PRIVATE meshinv::core benchmark::benchmark)

add_executable(generator_bench generator_bench.cpp)
meshinv_target_warnings(generator_bench)
target_link_libraries(generator_bench PRIVATE meshinv::core benchmark::benchmark)

add_executable(postprocess_bench postprocess_bench.cpp)
meshinv_target_warnings(postprocess_bench)
target_link_libraries(postprocess_bench PRIVATE meshinv::postprocess benchmark::benchmark)

# Not a benchmark: the inversion's accuracy over seeds on known samples (docs/reconstruction.md).
add_executable(reconstruction_eval reconstruction_eval.cpp)
meshinv_target_warnings(reconstruction_eval)
target_link_libraries(reconstruction_eval PRIVATE meshinv::core)

# End-to-end inversion time by stage (docs/performance.md).
add_executable(inversion_timing inversion_timing.cpp)
meshinv_target_warnings(inversion_timing)
target_link_libraries(inversion_timing PRIVATE meshinv::core)

# Pseudo-GT visibility and projection (docs/performance.md).
add_executable(pseudogt_bench pseudogt_bench.cpp)
meshinv_target_warnings(pseudogt_bench)
target_link_libraries(pseudogt_bench PRIVATE meshinv::core benchmark::benchmark embree)
# GAN training throughput by component (docs/performance.md, docs/training.md).
add_executable(train_timing train_timing.cpp)
meshinv_target_warnings(train_timing)
target_link_libraries(train_timing PRIVATE meshinv::core meshinv::test_support)

# IS-Net segmentation, warm and cold, and its load (docs/performance.md, docs/segmentation.md).
add_executable(segment_bench segment_bench.cpp)
meshinv_target_warnings(segment_bench)
target_link_libraries(segment_bench PRIVATE meshinv::segment benchmark::benchmark)

# Per-layer, per-operation profile of the official generator's forward and VJP (issue 23,
# docs/performance.md "Per-operation profile").
add_executable(generator_profile generator_profile.cpp)
meshinv_target_warnings(generator_profile)
target_link_libraries(generator_profile PRIVATE meshinv::core)

# The z screening's CPU time by batch size, and whether every size scores the same (issue 23,
# docs/performance.md "Fewer products").
add_executable(screening_batch screening_batch.cpp)
meshinv_target_warnings(screening_batch)
target_link_libraries(screening_batch PRIVATE meshinv::core)
