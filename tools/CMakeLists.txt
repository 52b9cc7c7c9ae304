# The `meshinv` command line.
add_executable(meshinv
  arguments.cpp
  generate_command.cpp
  meshinv.cpp
  postprocess_command.cpp
  reconstruct_command.cpp
  render_command.cpp
  template_command.cpp
  uv_checker.cpp
)
meshinv_target_warnings(meshinv)
find_package(nlohmann_json 3 REQUIRED)
target_link_libraries(meshinv PRIVATE meshinv::core meshinv::postprocess meshinv::reconstruction
  nlohmann_json::nlohmann_json)
install(TARGETS meshinv RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
