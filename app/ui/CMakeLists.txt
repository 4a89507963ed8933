# ui: the live teaching window: controls, BRDF plot, difference overlay, hot reload, keys.
add_library(onlab_ui STATIC brdf_plot.cpp controls.cpp difference_overlay.cpp hot_reload.cpp
            input.cpp run_loop.cpp screenshots.cpp)
onlab_layer(onlab_ui ui)
target_link_libraries(onlab_ui PUBLIC onlab_scene onlab_user onlab_gl onlab_base
  PRIVATE onlab_render onlab_platform onlab_brdf PkgConfig::IMGUI)
