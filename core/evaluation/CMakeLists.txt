# meshinv::evaluation — the evaluation of reconstructions on a dataset with ground truth
# (docs/evaluation.md): camera alignment, novel-view comparison, per-item metrics and the report,
# FID (Inception-v3 features, Fréchet distance) and the latent sensitivity study (Appendix C). Apart from meshinv::core because it uses the CGAL
# metrics of geometry/metrics.
find_package(nlohmann_json 3 REQUIRED)

add_library(meshinv_evaluation STATIC
  camera_alignment.cpp
  evaluation_comparison.cpp
  evaluation_report.cpp
  fid_protocol.cpp
  frechet_distance.cpp
  inception_features.cpp
  latent_sensitivity.cpp
  log_log_plot.cpp
  novel_views.cpp
  reconstruction_metrics.cpp
)
add_library(meshinv::evaluation ALIAS meshinv_evaluation)
meshinv_target_warnings(meshinv_evaluation)
target_link_libraries(meshinv_evaluation
  PUBLIC meshinv::core meshinv::metrics nlohmann_json::nlohmann_json)
