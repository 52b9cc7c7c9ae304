# The `meshinv` command line.
add_executable(meshinv
  arguments.cpp
  cancellation_signals.cpp
  dataset_command.cpp
  evaluate_command.cpp
  evaluate_compare_command.cpp
  evaluate_join_command.cpp
  evaluate_sensitivity_command.cpp
  generate_command.cpp
  inversion_arguments.cpp
  meshinv.cpp
  postprocess_command.cpp
  progress_bar.cpp
  pseudogt_command.cpp
  pseudogt_join_command.cpp
  reconstruct_command.cpp
  reconstruct_join_command.cpp
  render_command.cpp
  segment_command.cpp
  template_command.cpp
  train_command.cpp
)
meshinv_target_warnings(meshinv)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenMP REQUIRED)
target_link_libraries(meshinv PRIVATE meshinv::core meshinv::assets meshinv::dataset_render meshinv::pseudogt meshinv::postprocess meshinv::reconstruction meshinv::evaluation meshinv::segment
  nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX)
install(TARGETS meshinv RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# train draws its loss curves through meshinv::plot (no CGAL of its own).
target_link_libraries(meshinv PRIVATE meshinv::plot meshinv::training_run
  meshinv::launched_communicator)
