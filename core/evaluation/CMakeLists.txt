# meshinv::evaluation — the evaluation of reconstructions on a dataset with ground truth
# (docs/evaluation.md): camera alignment, novel-view comparison, per-item metrics and the report,
# FID (Inception-v3 features, Fréchet distance) and the latent sensitivity study (Appendix C). Apart from meshinv::core because it uses the CGAL
# metrics of geometry/metrics.
# The run of `meshinv evaluate` lives here too: an item's input, reconstruction (the job of
# meshinv::reconstruction), metrics and files (item_evaluation), the resumable loop over the rows
# and the report (evaluation_run, evaluation_header, fid_report).
find_package(nlohmann_json 3 REQUIRED)

add_library(meshinv_evaluation STATIC
  camera_alignment.cpp
  evaluation_comparison.cpp
  evaluation_header.cpp
  evaluation_report.cpp
  evaluation_run.cpp
  evaluation_shards.cpp
  fid_protocol.cpp
  fid_report.cpp
  frechet_distance.cpp
  inception_features.cpp
  item_evaluation.cpp
  item_features.cpp
  item_input.cpp
  item_record.cpp
  latent_sensitivity.cpp
  log_log_plot.cpp
  novel_views.cpp
  reconstruction_metrics.cpp
  sensitivity_report.cpp
)
add_library(meshinv::evaluation ALIAS meshinv_evaluation)
meshinv_target_warnings(meshinv_evaluation)
target_link_libraries(meshinv_evaluation
  PUBLIC meshinv::core meshinv::metrics meshinv::reconstruction nlohmann_json::nlohmann_json)
