# libFuzzer targets (MESHINV_BUILD_FUZZERS, clang only, not part of CI): see fuzz/README.md.
add_executable(model_file_fuzz model_file_fuzz.cpp)
target_link_libraries(model_file_fuzz PRIVATE meshinv::core)
target_link_options(model_file_fuzz PRIVATE -fsanitize=fuzzer)
