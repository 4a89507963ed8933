# scene: the scene model (grid rows, sigma columns, light, free spheres), its layout in pixels
# with the labels fitted to it, the difference rows' figures, the frame's plan (the tables it
# samples named as lut/'s, so lut/ is below), and the scene-file parser that the command line and
# the window both use.
add_library(onlab_scene STATIC difference_stats.cpp frame_plan.cpp label_caption.cpp label_layout.cpp label_legends.cpp layout.cpp
            scene.cpp scene_file.cpp)
onlab_layer(onlab_scene scene)
target_compile_definitions(onlab_scene PRIVATE
  ONLAB_SOURCE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
target_link_libraries(onlab_scene PUBLIC onlab_lut onlab_brdf onlab_base PRIVATE nlohmann_json::nlohmann_json)
