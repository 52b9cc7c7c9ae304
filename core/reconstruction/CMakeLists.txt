# meshinv::reconstruction — the job's mask (given, alpha or segmented), the files of a reconstruction (mesh, texture, report, pictures) and the
# bundled model's location, shared by `meshinv reconstruct` and the MeshLab plugin. Apart from
# meshinv::core because the output mesh is post-processed (meshinv::postprocess, CGAL).
find_package(nlohmann_json 3 REQUIRED)

add_library(meshinv_reconstruction STATIC
  batch_join.cpp
  batch_list.cpp
  batch_report.cpp
  batch_run.cpp
  default_model.cpp
  file_hash.cpp
  input_view.cpp
  job_mask.cpp
  job_progress.cpp
  output_frame.cpp
  overlay.cpp
  photo_projection.cpp
  photo_texture.cpp
  photo_texture_colour.cpp
  photo_texture_fill.cpp
  reconstruction_files.cpp
  reconstruction_job.cpp
  reconstruction_method.cpp
  reconstruction_report.cpp
  resize_image.cpp
  result_summary.cpp
  self_intersection_record.cpp
  shard_record.cpp
  staging_folder.cpp
)
add_library(meshinv::reconstruction ALIAS meshinv_reconstruction)
meshinv_target_warnings(meshinv_reconstruction)
target_link_libraries(meshinv_reconstruction
  PUBLIC meshinv::core meshinv::postprocess
  PUBLIC meshinv::segment  # job_mask.h: the segmenter for photos without a mask
  PUBLIC nlohmann_json::nlohmann_json  # input_view.h's JSON
  PRIVATE meshinv::plot
  PRIVATE OpenImageIO::OpenImageIO)
set_source_files_properties(default_model.cpp PROPERTIES COMPILE_DEFINITIONS
  "MESHINV_INSTALLED_MODELS_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/meshinv/models\";MESHINV_SOURCE_MODELS_DIR=\"${PROJECT_SOURCE_DIR}/samples/models\"")
# The bundled prior (issue 8), where default_model_path() looks for it after $MESHINV_MODEL.
install(FILES ${PROJECT_SOURCE_DIR}/samples/models/cars_small.safetensors
  DESTINATION ${CMAKE_INSTALL_DATADIR}/meshinv/models)
