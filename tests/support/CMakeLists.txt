# meshinv::test_support — the fixtures the tests and the benchmarks share, compiled once: the
# naive reference rasterizer, the tiny pseudo-GT set, and the suite's data and scratch paths
# (tests/test_support.h).
add_library(meshinv_test_support STATIC
  naive_rasterizer.cpp
  tiny_pseudogt.cpp
  ${PROJECT_SOURCE_DIR}/tests/test_support.cpp
)
add_library(meshinv::test_support ALIAS meshinv_test_support)
meshinv_target_warnings(meshinv_test_support)
target_link_libraries(meshinv_test_support PUBLIC meshinv::core)
target_compile_definitions(meshinv_test_support PRIVATE
  MESHINV_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data"
  MESHINV_TEST_SCRATCH_DIR="${MESHINV_TEST_SCRATCH_DIR}")
