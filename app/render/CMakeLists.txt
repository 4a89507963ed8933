# render: the forward renderer into its own framebuffer, the GLSL evaluator, labels, image output,
# the lookup tables' upload and preview, and the render report. Given a current context; it never
# makes one.
add_library(onlab_render STATIC eval_gl.cpp image_output.cpp labels.cpp lut_preview.cpp lut_texture.cpp plot_image.cpp
            renderer.cpp renderer_framebuffers.cpp renderer_impostors.cpp renderer_programs.cpp report.cpp sphere_mesh.cpp)
onlab_layer(onlab_render render)
target_compile_definitions(onlab_render PRIVATE ONLAB_VERSION="${PROJECT_VERSION}")
target_link_libraries(onlab_render PUBLIC onlab_scene onlab_user onlab_gl onlab_lut onlab_brdf onlab_base
  PRIVATE PkgConfig::OIIO nlohmann_json::nlohmann_json)
