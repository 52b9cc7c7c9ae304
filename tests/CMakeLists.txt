find_package(doctest REQUIRED)
include(doctest)

file(MAKE_DIRECTORY ${MESHINV_TEST_SCRATCH_DIR})

add_executable(meshinv_tests
  test_main.cpp
  core/dataset/dataset_test.cpp
  core/dataset/dataset_render_test.cpp
  core/dataset/dataset_run_test.cpp
  core/dataset/item_seed_test.cpp
  core/dataset/split_test.cpp
  core/inversion/direct_fit_test.cpp
  core/inversion/early_stop_test.cpp
  core/inversion/inverter_test.cpp
  core/evaluation/camera_alignment_test.cpp
  core/evaluation/evaluation_comparison_test.cpp
  core/evaluation/evaluation_report_test.cpp
  core/evaluation/evaluation_run_test.cpp
  core/evaluation/fid_protocol_test.cpp
  core/evaluation/frechet_distance_test.cpp
  core/evaluation/inception_features_test.cpp
  core/evaluation/input_view_fidelity_test.cpp
  core/evaluation/latent_sensitivity_test.cpp
  core/evaluation/novel_views_test.cpp
  core/inversion/objective_test.cpp
  core/inversion/pose_variables_test.cpp
  core/inversion/shape_refinement_test.cpp
  core/inversion/prepare_photo_test.cpp
  core/inversion/staged_optimisation_test.cpp
  core/loss/chamfer_mask_test.cpp
  core/loss/chamfer_texture_test.cpp
  core/loss/chamfer_texture_feature_test.cpp
  core/loss/chamfer_texture_pixel_test.cpp
  core/loss/latent_test.cpp
  core/loss/loss_options_test.cpp
  core/loss/mask_points_test.cpp
  core/loss/nearest_match_test.cpp
  core/loss/point_sampling_test.cpp
  core/loss/random_subset_test.cpp
  core/loss/silhouette_baselines_test.cpp
  core/loss/smoothness_test.cpp
  core/loss/texture_l1_test.cpp
  core/loss/vgg_features_test.cpp
  core/nn/activations_test.cpp
  core/nn/batch_norm_test.cpp
  core/nn/conv2d_test.cpp
  core/nn/linear_test.cpp
  core/nn/max_pool_test.cpp
  core/nn/narrow_conv2d_test.cpp
  core/nn/resize_bilinear_test.cpp
  core/nn/safetensors_test.cpp
  core/nn/spectral_norm_test.cpp
  core/nn/winograd3x3_test.cpp
  core/nn/bf16_products_test.cpp
  core/plot/curves_svg_test.cpp
  core/plot/loss_curves_svg_test.cpp
  core/plot/training_curves_svg_test.cpp
  core/prior/class_rule_test.cpp
  core/prior/generated_sample_test.cpp
  core/prior/generator_test.cpp
  core/prior/latent_file_test.cpp
  core/prior/model_axes_test.cpp
  core/prior/res_block_up_test.cpp
  core/prior/template_rings_test.cpp
  core/pseudogt/asset_shards_test.cpp
  core/pseudogt/gradient_visibility_test.cpp
  core/pseudogt/mesh_fit_test.cpp
  core/reconstruction/output_frame_test.cpp
  core/reconstruction/photo_texture_test.cpp
  core/reconstruction/reconstruction_job_test.cpp
  core/pseudogt/pseudogt_builder_test.cpp
  core/pseudogt/pseudogt_inputs_test.cpp
  core/pseudogt/pseudogt_set_test.cpp
  core/pseudogt/shape_fits_test.cpp
  core/reconstruction/batch_list_test.cpp
  core/reconstruction/batch_report_test.cpp
  core/reconstruction/batch_run_test.cpp
  core/reconstruction/job_progress_test.cpp
  core/reconstruction/staging_folder_test.cpp
  core/reconstruction/self_intersection_record_test.cpp
  core/render/renderer_test.cpp
  core/render/render_files_test.cpp
  core/render/render_input_test.cpp
  core/render/span_kernels_test.cpp
  core/render/texture_splats_test.cpp
  core/render/turntable_test.cpp
  core/render/turntable_files_test.cpp
  core/scaleout/communicator_test.cpp
  core/scaleout/shard_test.cpp
  core/segment/isnet_test.cpp
  core/segment/photo_segmentation_test.cpp
  core/segment/red_segmenter.cpp
  geometry/assets/canonical_frame_test.cpp
  geometry/assets/texture_atlas_test.cpp
  core/train/gan_losses_test.cpp
  core/train/gan_trainer_test.cpp
  core/train/patch_discriminator_test.cpp
  core/train/pseudogt_dataset_test.cpp
  core/train/sample_grid_test.cpp
  core/train/sample_grid_file_test.cpp
  core/train/spectral_norm_binding_test.cpp
  core/train/fitted_template_test.cpp
  core/train/training_report_test.cpp
  core/train/training_run_test.cpp
  core/train/uv_discriminator_test.cpp
  core/train/virtual_mirroring_test.cpp
  geometry/camera_json_test.cpp
  geometry/camera_test.cpp
  geometry/image_io_test.cpp
  geometry/local_frames_test.cpp
  geometry/map_sampling_test.cpp
  geometry/mesh_io_test.cpp
  geometry/mesh_from_arrays_test.cpp
  geometry/half_mesh_map_decoder_test.cpp
  geometry/mesh_map_decoder_test.cpp
  geometry/mesh_texture_path_test.cpp
  geometry/metrics/image_metrics_test.cpp
  geometry/metrics/metric_meshes.cpp
  geometry/metrics/surface_chamfer_test.cpp
  geometry/metrics/voxel_iou_test.cpp
  geometry/npy_test.cpp
  geometry/process_tag_test.cpp
  geometry/postprocess/mesh_checks_test.cpp
  geometry/postprocess/postprocess_test.cpp
  geometry/postprocess/postprocess_file_test.cpp
  geometry/postprocess/postprocess_summary_test.cpp
  geometry/postprocess/subdivide_test.cpp
  geometry/postprocess/surface_mesh_conversion_test.cpp
  geometry/postprocess/test_meshes.cpp
  geometry/postprocess/weld_seams_test.cpp
  geometry/symmetry_test.cpp
  geometry/template_sphere_test.cpp
  geometry/uv_checker_test.cpp
  geometry/texture_projection_test.cpp
  geometry/unit_ball_fit_test.cpp
  geometry/user_paths_test.cpp
  geometry/embree_scene_test.cpp
  plugin/meshinv_facade_test.cpp
)
meshinv_target_warnings(meshinv_tests)
target_link_libraries(meshinv_tests PRIVATE meshinv::plot meshinv::training_run meshinv::test_support
  meshinv::launched_communicator)
# The facade test runs the command line too (the same answer from both front ends).
add_dependencies(meshinv_tests meshinv)
set_source_files_properties(plugin/meshinv_facade_test.cpp PROPERTIES COMPILE_DEFINITIONS
  "MESHINV_CLI=\"$<TARGET_FILE:meshinv>\"")
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(meshinv_tests PRIVATE meshinv::core meshinv::assets meshinv::postprocess meshinv::pseudogt meshinv::dataset_render
  meshinv::reconstruction meshinv::evaluation meshinv::segment meshinv_plugin_facade doctest::doctest
  nlohmann_json::nlohmann_json)
# Only the renderer test opens parallel regions of its own (a backward nested in one); the other
# files keep their flags (and their ccache entries).
find_package(OpenMP REQUIRED)
set_source_files_properties(core/render/renderer_test.cpp PROPERTIES COMPILE_OPTIONS
  "${OpenMP_CXX_FLAGS}")
target_compile_definitions(meshinv_tests PRIVATE
  MESHINV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MESHINV_TEST_SCRATCH_DIR="${MESHINV_TEST_SCRATCH_DIR}")
# Passive OpenMP waiting: under ctest -j2 on 2 cores, spinning threads wait for a descheduled
# partner (the inversion tests ran 5-15x slower, docs/performance.md); results do not change.
doctest_discover_tests(meshinv_tests TEST_PREFIX "unit: "
  PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)

# Loading our files in the real MeshLab needs meshlabserver and an X server (Xvfb).
find_program(MESHINV_MESHLABSERVER meshlabserver)
find_program(MESHINV_XVFB_RUN xvfb-run)
if(MESHINV_MESHLABSERVER AND MESHINV_XVFB_RUN)
  target_sources(meshinv_tests PRIVATE geometry/meshlab_roundtrip_test.cpp
    geometry/postprocess/meshlab_postprocess_test.cpp)
  target_compile_definitions(meshinv_tests PRIVATE
    MESHINV_MESHLABSERVER="${MESHINV_MESHLABSERVER}" MESHINV_XVFB_RUN="${MESHINV_XVFB_RUN}")
else()
  message(WARNING "meshlabserver or xvfb-run not found: the MeshLab round-trip test is not built "
                  "(scripts/setup.sh installs both)")
endif()

# F18: the shipped and documented meshlabserver scripts list every parameter (no MeshLab needed).
add_test(NAME "faults: F18 .mlx scripts list every parameter" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/faults/f18_mlx_scripts_complete.sh ${PROJECT_SOURCE_DIR})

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

add_executable(loss_parity_dump parity/loss_parity_dump.cpp)
meshinv_target_warnings(loss_parity_dump)
target_link_libraries(loss_parity_dump PRIVATE meshinv::core)
set(loss_parity_dir ${MESHINV_TEST_SCRATCH_DIR}/loss_parity)
add_test(NAME "parity: dump losses" COMMAND ${CMAKE_COMMAND} -E make_directory ${loss_parity_dir})
add_test(NAME "parity: dump loss outputs" COMMAND loss_parity_dump ${loss_parity_dir})
add_test(NAME "parity: losses vs PyTorch" COMMAND ${MESHINV_TORCH_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/loss_parity.py ${loss_parity_dir})
set_tests_properties("parity: dump losses" PROPERTIES FIXTURES_SETUP loss_parity_folder)
set_tests_properties("parity: dump loss outputs" PROPERTIES
  FIXTURES_REQUIRED loss_parity_folder FIXTURES_SETUP loss_parity_data)
set_tests_properties("parity: losses vs PyTorch" PROPERTIES FIXTURES_REQUIRED loss_parity_data)

# VGG-19 up to relu3_1 on random weights in torchvision's layout, converted by tools/convert_vgg.py.
add_executable(vgg_parity_dump parity/vgg_parity_dump.cpp)
meshinv_target_warnings(vgg_parity_dump)
target_link_libraries(vgg_parity_dump PRIVATE meshinv::core)
set(vgg_dir ${MESHINV_TEST_SCRATCH_DIR}/vgg_parity)
add_test(NAME "parity: random vgg19 from PyTorch" COMMAND ${MESHINV_TORCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/parity/reference_vgg.py make ${vgg_dir})
add_test(NAME "parity: vgg folder" COMMAND ${CMAKE_COMMAND} -E make_directory ${vgg_dir})
add_test(NAME "parity: convert vgg19" COMMAND ${MESHINV_TORCH_PYTHON}
  ${PROJECT_SOURCE_DIR}/tools/convert_vgg.py ${vgg_dir}/vgg19.pth ${vgg_dir}/vgg.safetensors)
add_test(NAME "parity: run vgg19" COMMAND vgg_parity_dump ${vgg_dir}/vgg.safetensors ${vgg_dir})
add_test(NAME "parity: vgg19 vs PyTorch" COMMAND ${MESHINV_TORCH_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/reference_vgg.py compare ${vgg_dir})
set_tests_properties("parity: vgg folder" PROPERTIES FIXTURES_SETUP vgg_folder)
set_tests_properties("parity: random vgg19 from PyTorch" PROPERTIES
  FIXTURES_REQUIRED vgg_folder FIXTURES_SETUP vgg_checkpoint)
set_tests_properties("parity: convert vgg19" PROPERTIES
  FIXTURES_REQUIRED vgg_checkpoint FIXTURES_SETUP vgg_model)
set_tests_properties("parity: run vgg19" PROPERTIES
  FIXTURES_REQUIRED vgg_model FIXTURES_SETUP vgg_outputs)
set_tests_properties("parity: vgg19 vs PyTorch" PROPERTIES FIXTURES_REQUIRED vgg_outputs)

# Inception-v3 pool3 features (FID) on random weights in torchvision's layout, converted by
# tools/convert_inception.py, and the Fréchet distance against NumPy.
add_executable(inception_parity_dump parity/inception_parity_dump.cpp)
meshinv_target_warnings(inception_parity_dump)
target_link_libraries(inception_parity_dump PRIVATE meshinv::evaluation)
set(inception_dir ${MESHINV_TEST_SCRATCH_DIR}/inception_parity)
add_test(NAME "parity: inception folder" COMMAND ${CMAKE_COMMAND} -E make_directory ${inception_dir})
add_test(NAME "parity: random inception_v3 from PyTorch" COMMAND ${MESHINV_TORCH_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/reference_inception.py make ${inception_dir})
add_test(NAME "parity: convert inception_v3" COMMAND ${MESHINV_TORCH_PYTHON}
  ${PROJECT_SOURCE_DIR}/tools/convert_inception.py ${inception_dir}/inception_v3.pth
  ${inception_dir}/inception.safetensors)
add_test(NAME "parity: run inception_v3" COMMAND inception_parity_dump
  ${inception_dir}/inception.safetensors ${inception_dir} 107)
add_test(NAME "parity: inception_v3 and FID vs PyTorch" COMMAND ${MESHINV_TORCH_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/reference_inception.py compare ${inception_dir})
set_tests_properties("parity: inception folder" PROPERTIES FIXTURES_SETUP inception_folder)
set_tests_properties("parity: random inception_v3 from PyTorch" PROPERTIES
  FIXTURES_REQUIRED inception_folder FIXTURES_SETUP inception_checkpoint)
add_test(NAME "parity: converters refuse bad state dicts" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/converter_errors.sh ${MESHINV_TORCH_PYTHON} ${PROJECT_SOURCE_DIR}
  ${MESHINV_TEST_SCRATCH_DIR} ${vgg_dir}/vgg19.pth ${inception_dir}/inception_v3.pth)
set_tests_properties("parity: converters refuse bad state dicts" PROPERTIES
  FIXTURES_REQUIRED "vgg_checkpoint;inception_checkpoint")
set_tests_properties("parity: convert inception_v3" PROPERTIES
  FIXTURES_REQUIRED inception_checkpoint FIXTURES_SETUP inception_model)
set_tests_properties("parity: run inception_v3" PROPERTIES
  FIXTURES_REQUIRED inception_model FIXTURES_SETUP inception_outputs)
set_tests_properties("parity: inception_v3 and FID vs PyTorch" PROPERTIES
  FIXTURES_REQUIRED inception_outputs)

# The generator against a PyTorch re-implementation (random weights, small configuration, saved in
# the official checkpoint layout and converted by tools/convert_checkpoint.py) and against the
# official code's outputs in ../shared/oracle (skipped, visibly, where that folder is absent).
add_executable(generator_parity_dump parity/generator_parity_dump.cpp)
meshinv_target_warnings(generator_parity_dump)
target_link_libraries(generator_parity_dump PRIVATE meshinv::core)
set(generator_dir ${MESHINV_TEST_SCRATCH_DIR}/generator_parity)
set(converter ${PROJECT_SOURCE_DIR}/tools/convert_checkpoint.py)
add_test(NAME "parity: small generator checkpoint from PyTorch" COMMAND ${MESHINV_TORCH_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/reference_generator.py ${generator_dir})
add_test(NAME "parity: convert small generator checkpoint" COMMAND ${MESHINV_TORCH_PYTHON}
  ${converter} ${generator_dir}/checkpoint_latest.pth ${generator_dir}/model.safetensors)
add_test(NAME "parity: run small generator" COMMAND generator_parity_dump
  ${generator_dir}/model.safetensors ${generator_dir} ${generator_dir}/ours)
add_test(NAME "parity: small generator vs PyTorch" COMMAND ${MESHINV_TORCH_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/generator_parity.py ${generator_dir} ${generator_dir}/ours)
set_tests_properties("parity: small generator checkpoint from PyTorch" PROPERTIES
  FIXTURES_SETUP generator_checkpoint)
set_tests_properties("parity: convert small generator checkpoint" PROPERTIES
  FIXTURES_REQUIRED generator_checkpoint FIXTURES_SETUP generator_model)
set_tests_properties("parity: run small generator" PROPERTIES
  FIXTURES_REQUIRED generator_model FIXTURES_SETUP generator_outputs)
set_tests_properties("parity: small generator vs PyTorch" PROPERTIES
  FIXTURES_REQUIRED generator_outputs)

add_test(NAME "cli: generate command" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/generate_command.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${generator_dir}/model.safetensors)
set_tests_properties("cli: generate command" PROPERTIES FIXTURES_REQUIRED generator_model)

set(MESHINV_ORACLE_DIR ${PROJECT_SOURCE_DIR}/../shared/oracle CACHE PATH
  "Official-code reference outputs (checkpoint_latest.pth, expected_*.npy); tests skip without it")
set(oracle_out ${MESHINV_TEST_SCRATCH_DIR}/oracle_generator)
add_test(NAME "oracle: convert official-layout checkpoint" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/convert_oracle.sh ${MESHINV_TORCH_PYTHON} ${converter}
  ${MESHINV_ORACLE_DIR} ${oracle_out}/model.safetensors)
add_test(NAME "oracle: run generator" COMMAND generator_parity_dump ${oracle_out}/model.safetensors
  ${MESHINV_ORACLE_DIR} ${oracle_out}/ours ${CMAKE_CURRENT_SOURCE_DIR}/data/oracle/templates/uvsphere_16rings.obj)
add_test(NAME "oracle: generator vs official outputs" COMMAND ${MESHINV_TORCH_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/generator_parity.py ${MESHINV_ORACLE_DIR} ${oracle_out}/ours)
set_tests_properties("oracle: convert official-layout checkpoint" PROPERTIES
  FIXTURES_SETUP oracle_model SKIP_RETURN_CODE 77)
set_tests_properties("oracle: run generator" PROPERTIES
  FIXTURES_REQUIRED oracle_model FIXTURES_SETUP oracle_outputs SKIP_RETURN_CODE 77)
set_tests_properties("oracle: generator vs official outputs" PROPERTIES
  FIXTURES_REQUIRED oracle_outputs SKIP_RETURN_CODE 77)
# The same with bf16 products: its error against the official outputs, stated and bounded.
add_test(NAME "oracle: run generator, bf16" COMMAND generator_parity_dump
  ${oracle_out}/model.safetensors ${MESHINV_ORACLE_DIR} ${oracle_out}/ours_bf16
  ${CMAKE_CURRENT_SOURCE_DIR}/data/oracle/templates/uvsphere_16rings.obj bf16)
add_test(NAME "oracle: bf16 generator vs official outputs" COMMAND ${MESHINV_TORCH_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/generator_parity.py ${MESHINV_ORACLE_DIR} ${oracle_out}/ours_bf16
  --bf16)
set_tests_properties("oracle: run generator, bf16" PROPERTIES
  FIXTURES_REQUIRED oracle_model FIXTURES_SETUP oracle_bf16_outputs SKIP_RETURN_CODE 77)
set_tests_properties("oracle: bf16 generator vs official outputs" PROPERTIES
  FIXTURES_REQUIRED oracle_bf16_outputs SKIP_RETURN_CODE 77)

# IS-Net (docs/segmentation.md): a tiny random-weights network laid out like the real export,
# built with python3-onnx and converted by tools/convert_isnet.py, against the ONNX graph evaluated
# in PyTorch; then the real model (scripts/fetch-segmenter.sh) on a real photo, skipped (77) when it
# has not been fetched.
add_executable(isnet_parity_dump parity/isnet_parity_dump.cpp)
meshinv_target_warnings(isnet_parity_dump)
target_link_libraries(isnet_parity_dump PRIVATE meshinv::segment meshinv::reconstruction)
set(isnet_dir ${MESHINV_TEST_SCRATCH_DIR}/isnet_parity)
set(isnet_reference ${CMAKE_CURRENT_SOURCE_DIR}/parity/reference_isnet.py)
add_test(NAME "parity: isnet folder" COMMAND ${CMAKE_COMMAND} -E make_directory ${isnet_dir})
add_test(NAME "parity: tiny isnet onnx" COMMAND ${MESHINV_TORCH_PYTHON} ${isnet_reference}
  make ${isnet_dir})
add_test(NAME "parity: convert tiny isnet" COMMAND ${MESHINV_TORCH_PYTHON}
  ${PROJECT_SOURCE_DIR}/tools/convert_isnet.py ${isnet_dir}/model.onnx ${isnet_dir}/model.safetensors)
add_test(NAME "parity: run tiny isnet" COMMAND isnet_parity_dump ${isnet_dir}/model.safetensors
  ${isnet_dir}/input.npy ${isnet_dir}/ours.npy)
add_test(NAME "parity: tiny isnet vs PyTorch" COMMAND ${MESHINV_TORCH_PYTHON} ${isnet_reference}
  compare ${isnet_dir}/model.onnx ${isnet_dir}/input.npy ${isnet_dir}/ours.npy 1e-5)
set_tests_properties("parity: isnet folder" PROPERTIES FIXTURES_SETUP isnet_folder)
set_tests_properties("parity: tiny isnet onnx" PROPERTIES
  FIXTURES_REQUIRED isnet_folder FIXTURES_SETUP isnet_onnx)
set_tests_properties("parity: convert tiny isnet" PROPERTIES
  FIXTURES_REQUIRED isnet_onnx FIXTURES_SETUP isnet_model)
set_tests_properties("parity: run tiny isnet" PROPERTIES
  FIXTURES_REQUIRED isnet_model FIXTURES_SETUP isnet_outputs)
set_tests_properties("parity: tiny isnet vs PyTorch" PROPERTIES FIXTURES_REQUIRED isnet_outputs)
add_test(NAME "parity: convert_isnet refuses an unknown op" COMMAND ${MESHINV_TORCH_PYTHON}
  ${PROJECT_SOURCE_DIR}/tools/convert_isnet.py ${isnet_dir}/unknown_op.onnx ${isnet_dir}/refused.safetensors)
set_tests_properties("parity: convert_isnet refuses an unknown op" PROPERTIES FIXTURES_REQUIRED isnet_onnx
  PASS_REGULAR_EXPRESSION "unknown_op.onnx: node /stage1/leaky \\(LeakyRelu\\): op LeakyRelu is not one meshinv's IS-Net knows")

set(MESHINV_SEGMENTER_DIR ${PROJECT_SOURCE_DIR}/data/models CACHE PATH
  "Where scripts/fetch-segmenter.sh wrote isnet.safetensors and isnet.onnx; real-model tests skip without")
add_test(NAME "parity: real isnet photo input" COMMAND isnet_parity_dump --photo
  ${PROJECT_SOURCE_DIR}/samples/photos/torcs-car4-trb1_0006.png 1024 ${isnet_dir}/photo_input.npy)
add_test(NAME "parity: run real isnet" COMMAND isnet_parity_dump
  ${MESHINV_SEGMENTER_DIR}/isnet.safetensors ${isnet_dir}/photo_input.npy ${isnet_dir}/photo_ours.npy)
add_test(NAME "parity: real isnet vs PyTorch" COMMAND ${MESHINV_TORCH_PYTHON} ${isnet_reference}
  compare ${MESHINV_SEGMENTER_DIR}/isnet.onnx ${isnet_dir}/photo_input.npy
  ${isnet_dir}/photo_ours.npy 1e-3)
set_tests_properties("parity: real isnet photo input" PROPERTIES
  FIXTURES_REQUIRED isnet_folder FIXTURES_SETUP isnet_photo)
set_tests_properties("parity: run real isnet" PROPERTIES
  FIXTURES_REQUIRED isnet_photo FIXTURES_SETUP isnet_real_outputs SKIP_RETURN_CODE 77)
set_tests_properties("parity: real isnet vs PyTorch" PROPERTIES
  FIXTURES_REQUIRED isnet_real_outputs SKIP_RETURN_CODE 77)
add_test(NAME "cli: segment command" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/segment_command.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${MESHINV_TORCH_PYTHON} ${PROJECT_SOURCE_DIR}/tools)
add_test(NAME "cli: segment real photos" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/segment_real_photos.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${MESHINV_TORCH_PYTHON}
  ${PROJECT_SOURCE_DIR}/samples/photos ${MESHINV_SEGMENTER_DIR}/isnet.safetensors)
set_tests_properties("cli: segment real photos" PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME "cli: reconstruct without a mask" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/reconstruct_auto_mask.sh $<TARGET_FILE:meshinv>
  ${MESHINV_TEST_SCRATCH_DIR} ${MESHINV_TORCH_PYTHON} ${PROJECT_SOURCE_DIR}/tools)
set_tests_properties("cli: reconstruct without a mask" PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME "cli: reconstruct without a mask, real segmenter" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/reconstruct_auto_mask_real.sh $<TARGET_FILE:meshinv>
  ${MESHINV_TEST_SCRATCH_DIR} ${MESHINV_TORCH_PYTHON} ${PROJECT_SOURCE_DIR}/samples/photos
  ${PROJECT_SOURCE_DIR}/samples/models/cars_small.safetensors ${MESHINV_SEGMENTER_DIR}/isnet.safetensors)
set_tests_properties("cli: reconstruct without a mask, real segmenter" PROPERTIES
  SKIP_RETURN_CODE 77 ENVIRONMENT OMP_WAIT_POLICY=passive)

# The UV discriminators and the PatchGAN against a PyTorch re-implementation of §2.2 / §2.3.
add_executable(discriminator_parity_dump parity/discriminator_parity_dump.cpp)
meshinv_target_warnings(discriminator_parity_dump)
target_link_libraries(discriminator_parity_dump PRIVATE meshinv::core)
set(discriminator_dir ${MESHINV_TEST_SCRATCH_DIR}/discriminator_parity)
add_test(NAME "parity: run discriminators" COMMAND discriminator_parity_dump ${discriminator_dir})
add_test(NAME "parity: discriminators vs PyTorch" COMMAND ${MESHINV_TORCH_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/discriminator_parity.py ${discriminator_dir})
set_tests_properties("parity: run discriminators" PROPERTIES FIXTURES_SETUP discriminator_outputs)
set_tests_properties("parity: discriminators vs PyTorch" PROPERTIES
  FIXTURES_REQUIRED discriminator_outputs)

# A tiny pseudo-GT set for the train command's test (tests/support/tiny_pseudogt.h).
add_executable(make_tiny_pseudogt support/make_tiny_pseudogt.cpp)
meshinv_target_warnings(make_tiny_pseudogt)
target_link_libraries(make_tiny_pseudogt PRIVATE meshinv::test_support)
add_test(NAME "cli: train command" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/train_command.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} $<TARGET_FILE:make_tiny_pseudogt>)
set_tests_properties("cli: train command" PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
# Issue 21: data-parallel training under mpirun (skipped, 77, when MPI is not built).
add_test(NAME "cli: train over MPI" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/train_mpi.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} $<TARGET_FILE:make_tiny_pseudogt>
  ${MESHINV_MPI_BUILT} "${MPIEXEC_EXECUTABLE}")
# PROCESSORS 2: its ranks take both cores of the 2-core machines that run ctest -j2.
set_tests_properties("cli: train over MPI" PROPERTIES SKIP_RETURN_CODE 77 PROCESSORS 2
  ENVIRONMENT OMP_WAIT_POLICY=passive)

# find_package(meshinv) works for a downstream project (install, configure, build, run).
add_test(NAME "package: find_package(meshinv) consumer" COMMAND ${CMAKE_COMMAND}
  -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
  -DWORK_DIR=${MESHINV_TEST_SCRATCH_DIR}/consumer -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run_consumer.cmake)
add_test(NAME "cli: postprocess command" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/postprocess_command.sh $<TARGET_FILE:meshinv>
  ${MESHINV_TEST_SCRATCH_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/data)
add_test(NAME "cli: render command" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_command.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/data)

add_test(NAME "cli: reconstruct command" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/reconstruct_command.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${generator_dir}/model.safetensors)
set_tests_properties("cli: reconstruct command" PROPERTIES FIXTURES_REQUIRED generator_model
  ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME "cli: reconstruct --early-stop" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/reconstruct_early_stop.sh $<TARGET_FILE:meshinv>
  ${MESHINV_TEST_SCRATCH_DIR} ${generator_dir}/model.safetensors)
set_tests_properties("cli: reconstruct --early-stop" PROPERTIES FIXTURES_REQUIRED generator_model
  ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME "cli: reconstruct --texture photo|generated" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/reconstruct_photo_texture.sh $<TARGET_FILE:meshinv>
  ${MESHINV_TEST_SCRATCH_DIR} ${generator_dir}/model.safetensors)
set_tests_properties("cli: reconstruct --texture photo|generated" PROPERTIES
  FIXTURES_REQUIRED generator_model ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME "cli: reconstruct --no-prior" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/reconstruct_no_prior.sh $<TARGET_FILE:meshinv>
  ${MESHINV_TEST_SCRATCH_DIR} ${generator_dir}/model.safetensors ${PROJECT_SOURCE_DIR}/samples/photos)
set_tests_properties("cli: reconstruct --no-prior" PROPERTIES FIXTURES_REQUIRED generator_model
  ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME "cli: reconstruct --batch shards and join" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/reconstruct_batch_join.sh $<TARGET_FILE:meshinv>
  ${MESHINV_TEST_SCRATCH_DIR} ${PROJECT_SOURCE_DIR}/samples/photos)
set_tests_properties("cli: reconstruct --batch shards and join" PROPERTIES
  ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME "cli: reconstruct and evaluate --vgg" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/reconstruct_vgg.sh $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR}
  ${generator_dir}/model.safetensors ${MESHINV_TORCH_PYTHON} ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: reconstruct and evaluate --vgg" PROPERTIES FIXTURES_REQUIRED generator_model
  ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME "faults: F1 reconstruct --batch goes on after bad rows" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/faults/f01_reconstruct_batch_bad_row.sh $<TARGET_FILE:meshinv>
  ${MESHINV_TEST_SCRATCH_DIR} ${PROJECT_SOURCE_DIR}/samples/photos)
set_tests_properties("faults: F1 reconstruct --batch goes on after bad rows" PROPERTIES
  ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME "cli: bundled prior reconstructs a held-out car" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/bundled_prior.sh $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR}
  ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: bundled prior reconstructs a held-out car" PROPERTIES
  ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME "cli: reconstruct --precision fp32|bf16|auto" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/reconstruct_precision.sh $<TARGET_FILE:meshinv>
  ${MESHINV_TEST_SCRATCH_DIR} ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: reconstruct --precision fp32|bf16|auto" PROPERTIES
  ENVIRONMENT OMP_WAIT_POLICY=passive)

# Issue 22's fault campaign: one script per finding, each failing on the code before its fix.
foreach(finding f04_signals f05_atomic_commit f14_created_folders f15_batch_list)
  add_test(NAME "faults: ${finding}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults/${finding}.sh
    $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${generator_dir}/model.safetensors)
  set_tests_properties("faults: ${finding}" PROPERTIES FIXTURES_REQUIRED generator_model
    ENVIRONMENT OMP_WAIT_POLICY=passive)
endforeach()
add_test(NAME "faults: f12_user_errors" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults/f12_user_errors.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${generator_dir}/model.safetensors
  $<TARGET_FILE:make_tiny_pseudogt>)
set_tests_properties("faults: f12_user_errors" PROPERTIES FIXTURES_REQUIRED generator_model)
add_test(NAME "faults: f16_temporary_names" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/faults/f16_temporary_names.sh $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR})

# Real 3D assets (scripts/fetch-assets.sh; scripts/test.sh fetches the small packages) through
# assimp, the canonical frame, and `meshinv dataset render` end to end. Skipped (exit 77) when the
# assets are absent.
set(MESHINV_ASSETS_DIR ${PROJECT_SOURCE_DIR}/data/assets CACHE PATH
  "Assets fetched by scripts/fetch-assets.sh; the asset tests skip without them")
add_executable(meshinv_asset_tests assets/asset_tests.cpp)
meshinv_target_warnings(meshinv_asset_tests)
target_link_libraries(meshinv_asset_tests PRIVATE meshinv::test_support meshinv::core meshinv::assets doctest::doctest
  nlohmann_json::nlohmann_json)
target_compile_definitions(meshinv_asset_tests PRIVATE
  MESHINV_ASSETS_DIR="${MESHINV_ASSETS_DIR}"
  MESHINV_ASSET_TABLE="${PROJECT_SOURCE_DIR}/samples/datasets/cars.csv"
  MESHINV_CLI="$<TARGET_FILE:meshinv>"
  MESHINV_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  MESHINV_TEST_SCRATCH_DIR="${MESHINV_TEST_SCRATCH_DIR}")
add_dependencies(meshinv_asset_tests meshinv)
add_test(NAME "assets: real assets and dataset render" COMMAND meshinv_asset_tests)
set_tests_properties("assets: real assets and dataset render" PROPERTIES SKIP_RETURN_CODE 77
  ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME "cli: pseudogt command" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/pseudogt_command.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties("cli: pseudogt command" PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME "cli: pseudogt per-asset shapes" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/pseudogt_per_asset.sh $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties("cli: pseudogt per-asset shapes" PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
add_test(NAME "cli: pseudogt shards and join" COMMAND bash
  ${CMAKE_CURRENT_SOURCE_DIR}/cli/pseudogt_shards.sh $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR}
  ${CMAKE_CURRENT_SOURCE_DIR}/data)
set_tests_properties("cli: pseudogt shards and join" PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
# Fault campaign 2026-12-18, the findings and notes of pseudogt and dataset render (tests/faults/):
# each fails before its fix.
foreach(fault f02_pseudogt_bad_camera f11_pseudogt_option_bounds f16_pseudogt_skip_reasons
    notes_dataset_seed)
  add_test(NAME "faults: ${fault}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults/${fault}.sh
    $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR})
  set_tests_properties("faults: ${fault}" PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
endforeach()

# The MeshLab plugin through the real meshlabserver under Xvfb (tests/plugin/meshlab_plugin.sh);
# skipped, saying why, where the plugin is not built.
if(TARGET meshinv_meshlab_plugin)
  add_test(NAME "plugin: meshlabserver replays reconstruct.mlx and project.mlx" COMMAND bash
    ${CMAKE_CURRENT_SOURCE_DIR}/plugin/meshlab_plugin.sh $<TARGET_FILE:meshinv>
    $<TARGET_FILE:meshinv_meshlab_plugin> ${MESHINV_TEST_SCRATCH_DIR} ${generator_dir}/model.safetensors)
else()
  add_test(NAME "plugin: meshlabserver replays reconstruct.mlx and project.mlx" COMMAND bash
    ${CMAKE_CURRENT_SOURCE_DIR}/plugin/meshlab_plugin.sh --absent "${MESHINV_PLUGIN_SKIP_REASON}")
endif()
set_tests_properties("plugin: meshlabserver replays reconstruct.mlx and project.mlx" PROPERTIES
  FIXTURES_REQUIRED generator_model SKIP_RETURN_CODE 77 ENVIRONMENT OMP_WAIT_POLICY=passive)

# The evaluation metrics against a NumPy re-implementation of their definitions.
add_executable(metrics_parity_dump parity/metrics_parity_dump.cpp)
meshinv_target_warnings(metrics_parity_dump)
target_link_libraries(metrics_parity_dump PRIVATE meshinv::evaluation)
set(metrics_parity_dir ${MESHINV_TEST_SCRATCH_DIR}/metrics_parity)
add_test(NAME "parity: metrics folder" COMMAND ${CMAKE_COMMAND} -E make_directory ${metrics_parity_dir})
add_test(NAME "parity: dump metrics" COMMAND metrics_parity_dump ${metrics_parity_dir})
add_test(NAME "parity: metrics vs NumPy" COMMAND ${MESHINV_TORCH_PYTHON}
  ${CMAKE_CURRENT_SOURCE_DIR}/parity/metrics_parity.py ${metrics_parity_dir})
set_tests_properties("parity: metrics folder" PROPERTIES FIXTURES_SETUP metrics_parity_folder)
set_tests_properties("parity: dump metrics" PROPERTIES
  FIXTURES_REQUIRED metrics_parity_folder FIXTURES_SETUP metrics_parity_data)
set_tests_properties("parity: metrics vs NumPy" PROPERTIES FIXTURES_REQUIRED metrics_parity_data)

add_test(NAME "cli: evaluate command" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/evaluate_command.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${generator_dir}/model.safetensors
  ${CMAKE_CURRENT_SOURCE_DIR}/data ${inception_dir}/inception.safetensors)
set_tests_properties("cli: evaluate command" PROPERTIES FIXTURES_REQUIRED "generator_model;inception_model"
  ENVIRONMENT OMP_WAIT_POLICY=passive)

# Issue 22's fault campaign: one script per finding, each failing on the code before its fix.
set(faults_model ${PROJECT_SOURCE_DIR}/samples/models/cars_small.safetensors)
foreach(fault f06_full_disk f09_camera_values f10_nonfinite_generator f11_header_sizes
    f12_folders notes_bounds_seeds)
  add_test(NAME "faults: ${fault}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults/${fault}.sh
    $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${faults_model})
  # Seconds when fixed; the old code ran some of these until killed.
  set_tests_properties("faults: ${fault}" PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300
    ENVIRONMENT OMP_WAIT_POLICY=passive)
endforeach()
foreach(fault f08_refused_faces f13_render_all_or_nothing f16_f17_nonfinite_meshes)
  add_test(NAME "faults: ${fault}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults/${fault}.sh
    $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR})
endforeach()
# Fault tests of the evaluation (issue 22: F1's evaluate part, F3, F7, F17's evaluate part) on a
# tiny dataset of samples/photos and the bundled prior, with the campaign's bad rows.
foreach(fault f01_evaluate_bad_row f03_evaluate_huge_gt f07_evaluate_no_half_item
        f17_evaluate_nonfinite_gt)
  add_test(NAME "faults: ${fault}" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/faults/${fault}.sh
    $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${PROJECT_SOURCE_DIR})
  set_tests_properties("faults: ${fault}" PROPERTIES ENVIRONMENT OMP_WAIT_POLICY=passive)
endforeach()

# Issue 21: sharded runs on a real single-node Slurm (skipped without root or slurm-wlm + munge).
add_test(NAME "cli: slurm arrays" COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/slurm_array.sh
  $<TARGET_FILE:meshinv> ${MESHINV_TEST_SCRATCH_DIR} ${generator_dir}/model.safetensors
  ${PROJECT_SOURCE_DIR})
set_tests_properties("cli: slurm arrays" PROPERTIES FIXTURES_REQUIRED generator_model
  SKIP_RETURN_CODE 77 TIMEOUT 1200 ENVIRONMENT OMP_WAIT_POLICY=passive)
