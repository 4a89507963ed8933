# gl: GL plumbing under both the platforms and the renderer: GLEW routed through a platform's
# loader, the GL 1.1 table, object owners and programs, shader-source expansion.
add_library(onlab_gl STATIC gl.cpp gl11.cpp glew_routing.cpp shader_source.cpp)
onlab_layer(onlab_gl gl)
target_compile_definitions(onlab_gl PRIVATE
  ONLAB_SOURCE_GLSL_DIR="${PROJECT_SOURCE_DIR}/glsl")
# gl.h includes GL/glew.h, so GLEW's headers are part of this layer's interface.
target_link_libraries(onlab_gl PUBLIC onlab_base GLEW::GLEW PRIVATE ${CMAKE_DL_LIBS})
