# meshinv::plot — curves drawn as SVG: the inversion's loss curves (reconstruct, the MeshLab plugin)
# and GAN training's (train). Apart from meshinv::reconstruction so that training draws its curves
# without linking CGAL (meshinv::postprocess).
add_library(meshinv_plot STATIC
  curves_svg.cpp
  loss_curves_svg.cpp
  training_curves_svg.cpp
)
add_library(meshinv::plot ALIAS meshinv_plot)
meshinv_target_warnings(meshinv_plot)
target_link_libraries(meshinv_plot PUBLIC meshinv::core)
