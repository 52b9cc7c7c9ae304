# meshinv::core — the method: renderer (and, with later issues, generator, losses, inversion).
find_package(OpenMP REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_library(meshinv_core STATIC
  dataset/backgrounds.cpp
  dataset/dataset_manifest.cpp
  dataset/dataset_view.cpp
  dataset/item_seed.cpp
  dataset/random_view.cpp
  dataset/split.cpp
  # In core, not meshinv::evaluation: `meshinv reconstruct` reports the input-view fidelity too.
  evaluation/input_view_fidelity.cpp
  inversion/camera_estimation.cpp
  inversion/camera_fine_tuning.cpp
  inversion/chamfer_terms.cpp
  inversion/direct_fit.cpp
  inversion/direct_objective.cpp
  inversion/early_stop.cpp
  inversion/inversion_options.cpp
  inversion/inverter.cpp
  inversion/objective.cpp
  inversion/phase_profile.cpp
  inversion/pose_variables.cpp
  inversion/prepare_photo.cpp
  inversion/shape_refinement.cpp
  inversion/staged_optimisation.cpp
  inversion/synthetic_photo.cpp
  loss/chamfer_mask.cpp
  loss/chamfer_texture.cpp
  loss/chamfer_texture_feature.cpp
  loss/chamfer_texture_pixel.cpp
  loss/latent.cpp
  loss/loss_options.cpp
  loss/mask_points.cpp
  loss/nearest_match.cpp
  loss/point_sampling.cpp
  loss/random_subset.cpp
  loss/silhouette_baselines.cpp
  loss/smoothness.cpp
  loss/texture_l1.cpp
  loss/vgg_features.cpp
  nn/activations.cpp
  nn/adam.cpp
  nn/batch_norm.cpp
  nn/bf16_packed_matrix.cpp
  nn/conditional_batch_norm.cpp
  nn/conv2d.cpp
  nn/embedding.cpp
  nn/instance_norm.cpp
  nn/linear.cpp
  nn/narrow_conv2d.cpp
  nn/space_to_depth.cpp
  nn/padding.cpp
  nn/pooling.cpp
  nn/precision.cpp
  nn/resize_bilinear.cpp
  nn/safetensors.cpp
  nn/spectral_norm.cpp
  nn/state_dict.cpp
  nn/tensor.cpp
  nn/upsample.cpp
  nn/winograd3x3.cpp
  prior/class_rule.cpp
  prior/generated_sample.cpp
  prior/generator.cpp
  prior/generator_config.cpp
  prior/generator_file.cpp
  prior/latent_file.cpp
  prior/latent_sampling.cpp
  prior/model_axes.cpp
  prior/res_block_up.cpp
  prior/template_rings.cpp
  pseudogt/gradient_visibility.cpp
  pseudogt/mesh_fit.cpp
  pseudogt/mesh_map_file.cpp
  pseudogt/pseudogt_set.cpp
  pseudogt/visibility_agreement.cpp
  render/renderer.cpp
  render/render_files.cpp
  render/render_input.cpp
  render/texture_splats.cpp
  render/tile_bins.cpp
  render/turntable.cpp
  render/turntable_files.cpp
  scaleout/communicator.cpp
  scaleout/rank_agreement.cpp
  scaleout/shard.cpp
  train/batch_renderer.cpp
  train/fitted_template.cpp
  train/gan_losses.cpp
  train/gan_trainer.cpp
  train/generator_average.cpp
  train/gradient_sum.cpp
  train/patch_discriminator.cpp
  train/pseudogt_dataset.cpp
  train/sample_grid.cpp
  train/sample_grid_file.cpp
  train/spectral_norm_binding.cpp
  train/trainable_generator.cpp
  train/training_config.cpp
  train/training_report.cpp
  train/uv_discriminator.cpp
  train/uv_discriminators.cpp
  train/virtual_mirroring.cpp
)
add_library(meshinv::core ALIAS meshinv_core)
# The bf16 products (nn/bf16_products.h) are compiled for AVX-512 + BF16 in their own translation
# unit whatever MESHINV_NATIVE says, and chosen at run time (nn/precision.cpp).
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag("-mavx512f -mavx512bw -mavx512vl -mavx512bf16" MESHINV_COMPILER_HAS_AVX512BF16)
if(MESHINV_COMPILER_HAS_AVX512BF16 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  target_sources(meshinv_core PRIVATE nn/bf16_products.cpp)
  set_source_files_properties(nn/bf16_products.cpp PROPERTIES
    COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512vl;-mavx512bf16")
  set_source_files_properties(nn/precision.cpp PROPERTIES COMPILE_DEFINITIONS MESHINV_BF16_KERNELS)
  message(STATUS "bf16 products: built (AVX512_BF16, chosen at run time)")
else()
  target_sources(meshinv_core PRIVATE nn/bf16_products_unavailable.cpp)
  message(STATUS "bf16 products: not built (the compiler or target has no AVX512_BF16)")
endif()
set_target_properties(meshinv_core PROPERTIES EXPORT_NAME core)
meshinv_target_warnings(meshinv_core)
target_link_libraries(meshinv_core PUBLIC meshinv::geometry
  # Header-only and used only inside nn/safetensors.cpp: not a dependency of the installed package.
  PRIVATE OpenMP::OpenMP_CXX $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>)

install(TARGETS meshinv_core EXPORT meshinvTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
file(GLOB dataset_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dataset/*.h)
install(FILES ${dataset_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshinv/core/dataset)
file(GLOB render_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/render/*.h)
install(FILES ${render_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshinv/core/render)
file(GLOB loss_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/loss/*.h)
install(FILES ${loss_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshinv/core/loss)
file(GLOB nn_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/nn/*.h)
install(FILES ${nn_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshinv/core/nn)
file(GLOB inversion_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inversion/*.h)
install(FILES ${inversion_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshinv/core/inversion)
file(GLOB pseudogt_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pseudogt/*.h)
install(FILES ${pseudogt_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshinv/core/pseudogt)
file(GLOB train_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/train/*.h)
install(FILES ${train_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshinv/core/train)
file(GLOB scaleout_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scaleout/*.h)
install(FILES ${scaleout_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshinv/core/scaleout)
file(GLOB prior_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/prior/*.h)
install(FILES ${prior_headers} DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/meshinv/core/prior)

# SVG curves of the inversion and of training (no CGAL).
add_subdirectory(plot)

# The run of `meshinv train` (start or resume, the loop, the checkpoints and products): apart from
# meshinv::core because it draws the loss curves through meshinv::plot.
add_library(meshinv_training_run STATIC train/training_run.cpp)
add_library(meshinv::training_run ALIAS meshinv_training_run)
meshinv_target_warnings(meshinv_training_run)
target_link_libraries(meshinv_training_run PUBLIC meshinv::plot)

# Data-parallel training over MPI (issue 21; docs/training.md), optional at build time:
# MESHINV_WITH_MPI AUTO (when Open MPI is found), ON (fail without it) or OFF. The MPI
# communicator is its own library; meshinv::launched_communicator picks it at run time under
# mpirun, so meshinv::core and the installed package never depend on MPI.
set(MESHINV_WITH_MPI AUTO CACHE STRING
  "Data-parallel training over MPI: ON, OFF, or AUTO (when MPI is found)")
set_property(CACHE MESHINV_WITH_MPI PROPERTY STRINGS AUTO ON OFF)
set(MESHINV_MPI_BUILT OFF)
if(NOT MESHINV_WITH_MPI STREQUAL "OFF")
  find_package(MPI COMPONENTS CXX QUIET)
  if(MPI_CXX_FOUND)
    set(MESHINV_MPI_BUILT ON)
  elseif(MESHINV_WITH_MPI STREQUAL "ON")
    message(FATAL_ERROR "MESHINV_WITH_MPI is ON but no MPI was found (install libopenmpi-dev)")
  endif()
endif()
set(MESHINV_MPI_BUILT ${MESHINV_MPI_BUILT} PARENT_SCOPE)
add_library(meshinv_launched_communicator STATIC scaleout/launched_communicator.cpp)
add_library(meshinv::launched_communicator ALIAS meshinv_launched_communicator)
meshinv_target_warnings(meshinv_launched_communicator)
target_link_libraries(meshinv_launched_communicator PUBLIC meshinv::core)
if(MESHINV_MPI_BUILT)
  message(STATUS "MPI training: built (MPI ${MPI_CXX_VERSION}, ${MPIEXEC_EXECUTABLE})")
  add_library(meshinv_mpi_communicator STATIC scaleout/mpi_communicator.cpp)
  meshinv_target_warnings(meshinv_mpi_communicator)
  target_link_libraries(meshinv_mpi_communicator PUBLIC meshinv::core PRIVATE MPI::MPI_CXX)
  target_link_libraries(meshinv_launched_communicator PRIVATE meshinv_mpi_communicator)
  target_compile_definitions(meshinv_launched_communicator PRIVATE MESHINV_WITH_MPI)
elseif(MESHINV_WITH_MPI STREQUAL "OFF")
  message(STATUS "MPI training: NOT built (MESHINV_WITH_MPI is OFF): meshinv train is one process")
else()
  message(STATUS "MPI training: NOT built (no MPI found; libopenmpi-dev): meshinv train is one "
    "process")
endif()

# Reconstruction output files, shared by the CLI and the MeshLab plugin (links CGAL through postprocess).
add_subdirectory(reconstruction)

# Evaluation metrics, report and the sensitivity study (links CGAL through geometry/metrics).
add_subdirectory(evaluation)

# Rendering a dataset from real assets (`meshinv dataset render`, docs/datasets.md): apart from
# meshinv::core because it imports the assets (meshinv::assets, assimp).
add_library(meshinv_dataset_render STATIC
  dataset/dataset_render.cpp
  dataset/dataset_run.cpp
  dataset/prepared_asset.cpp
)
add_library(meshinv::dataset_render ALIAS meshinv_dataset_render)
meshinv_target_warnings(meshinv_dataset_render)
target_link_libraries(meshinv_dataset_render
  PUBLIC meshinv::core meshinv::assets nlohmann_json::nlohmann_json)
# The committed asset tables (samples/datasets/), the default of `meshinv dataset render --table`.
target_compile_definitions(meshinv_dataset_render PRIVATE
  MESHINV_SAMPLES_DIR="${PROJECT_SOURCE_DIR}/samples")

# IS-Net, the segmenter that makes a mask from a photo (docs/segmentation.md), on meshinv::core's
# layers; its model is fetched at set-up (scripts/fetch-segmenter.sh), never installed by the build.
add_library(meshinv_segment STATIC
  segment/default_segmenter.cpp
  segment/isnet.cpp
  segment/isnet_graph.cpp
  segment/photo_segmentation.cpp
)
add_library(meshinv::segment ALIAS meshinv_segment)
meshinv_target_warnings(meshinv_segment)
target_link_libraries(meshinv_segment PUBLIC meshinv::core
  PRIVATE OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
set_source_files_properties(segment/default_segmenter.cpp PROPERTIES COMPILE_DEFINITIONS
  "MESHINV_INSTALLED_MODELS_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/meshinv/models\";MESHINV_SOURCE_SEGMENTER_DIR=\"${PROJECT_SOURCE_DIR}/data/models\"")

# Building a pseudo-GT set (`meshinv pseudogt`, docs/pseudogt.md): the inputs, the per-view and
# per-asset fits, the items and the set's summary. Apart from meshinv::core because the shape
# metrics use the CGAL metrics of geometry/metrics.
add_library(meshinv_pseudogt STATIC
  pseudogt/asset_shards.cpp
  pseudogt/asset_shapes.cpp
  pseudogt/pseudogt_builder.cpp
  pseudogt/pseudogt_inputs.cpp
  pseudogt/pseudogt_item.cpp
  pseudogt/pseudogt_join.cpp
  pseudogt/pseudogt_summary.cpp
  pseudogt/shape_fits.cpp
)
add_library(meshinv::pseudogt ALIAS meshinv_pseudogt)
meshinv_target_warnings(meshinv_pseudogt)
target_link_libraries(meshinv_pseudogt
  PUBLIC meshinv::core meshinv::metrics nlohmann_json::nlohmann_json PRIVATE OpenMP::OpenMP_CXX)
