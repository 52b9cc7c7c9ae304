find_package(doctest REQUIRED)
include(doctest)

set(MESHINV_TEST_SCRATCH_DIR ${CMAKE_CURRENT_BINARY_DIR}/scratch)
file(MAKE_DIRECTORY ${MESHINV_TEST_SCRATCH_DIR})

add_executable(meshinv_tests
  test_main.cpp
  test_support.cpp
  support/naive_rasterizer.cpp
  core/nn/activations_test.cpp
  core/nn/batch_norm_test.cpp
  core/nn/conv2d_test.cpp
  core/nn/linear_test.cpp
  core/nn/safetensors_test.cpp
  core/nn/spectral_norm_test.cpp
  core/render/renderer_test.cpp
  core/render/turntable_test.cpp
  geometry/camera_json_test.cpp
  geometry/camera_test.cpp
  geometry/image_io_test.cpp
  geometry/local_frames_test.cpp
  geometry/map_sampling_test.cpp
  geometry/mesh_io_test.cpp
  geometry/mesh_map_decoder_test.cpp
  geometry/npy_test.cpp
  geometry/symmetry_test.cpp
  geometry/template_sphere_test.cpp
)
meshinv_target_warnings(meshinv_tests)
target_link_libraries(meshinv_tests PRIVATE meshinv::core doctest::doctest)
target_compile_definitions(meshinv_tests PRIVATE
  MESHINV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MESHINV_TEST_SCRATCH_DIR="${MESHINV_TEST_SCRATCH_DIR}")
doctest_discover_tests(meshinv_tests TEST_PREFIX "unit: ")

# Loading our files in the real MeshLab needs meshlabserver and an X server (Xvfb).
find_program(MESHINV_MESHLABSERVER meshlabserver)
find_program(MESHINV_XVFB_RUN xvfb-run)
if(MESHINV_MESHLABSERVER AND MESHINV_XVFB_RUN)
  target_sources(meshinv_tests PRIVATE geometry/meshlab_roundtrip_test.cpp)
  target_compile_definitions(meshinv_tests PRIVATE
    MESHINV_MESHLABSERVER="${MESHINV_MESHLABSERVER}" MESHINV_XVFB_RUN="${MESHINV_XVFB_RUN}")
else()
  message(WARNING "meshlabserver or xvfb-run not found: the MeshLab round-trip test is not built "
                  "(scripts/setup.sh installs both)")
endif()

add_test(NAME "cli: template command" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/template_command.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR})

# Parity with a PyTorch re-implementation of the reference formulas (Debian's python3-torch).
add_executable(geometry_parity_dump parity/geometry_parity_dump.cpp)
meshinv_target_warnings(geometry_parity_dump)
target_link_libraries(geometry_parity_dump PRIVATE meshinv::geometry)
set(MESHINV_TORCH_PYTHON /usr/bin/python3 CACHE FILEPATH
  "Python with torch and numpy for the parity tests (Debian's python3-torch)")
set(parity_dir ${MESHINV_TEST_SCRATCH_DIR}/geometry_parity)
add_test(NAME "parity: dump geometry" COMMAND ${CMAKE_COMMAND} -E make_directory ${parity_dir})
add_test(NAME "parity: dump geometry outputs" COMMAND geometry_parity_dump ${parity_dir})
add_test(NAME "parity: geometry vs PyTorch" COMMAND ${MESHINV_TORCH_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/geometry_parity.py ${parity_dir})
set_tests_properties("parity: dump geometry" PROPERTIES FIXTURES_SETUP parity_folder)
set_tests_properties("parity: dump geometry outputs" PROPERTIES
  FIXTURES_REQUIRED parity_folder FIXTURES_SETUP geometry_parity_data)
set_tests_properties("parity: geometry vs PyTorch" PROPERTIES FIXTURES_REQUIRED geometry_parity_data)

# find_package(meshinv) works for a downstream project (install, configure, build, run).
add_test(NAME "package: find_package(meshinv) consumer" COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
  -DWORK_DIR=${MESHINV_TEST_SCRATCH_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
add_test(NAME "cli: render command" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_command.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/data)
