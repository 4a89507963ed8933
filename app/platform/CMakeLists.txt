# platform: one file per GL context backend (OSMesa, EGL surfaceless, GLFW), the only files that
# include their system headers; OSMesa, EGL, GLFW and ImGui's GLFW backend stay private here.
add_library(onlab_platform STATIC egl_context.cpp glfw_window.cpp headless.cpp keep_loaded.cpp
            osmesa_context.cpp)
onlab_layer(onlab_platform platform)
target_link_libraries(onlab_platform PUBLIC onlab_gl onlab_base
  PRIVATE PkgConfig::OSMESA PkgConfig::GLFW PkgConfig::IMGUI ${CMAKE_DL_LIBS})
if(EGL_FOUND)
  target_link_libraries(onlab_platform PRIVATE PkgConfig::EGL)
  target_compile_definitions(onlab_platform PRIVATE ONLAB_HAVE_EGL)
endif()
if(ONLAB_SANITIZE)
  set_source_files_properties(keep_loaded.cpp PROPERTIES COMPILE_DEFINITIONS ONLAB_SANITIZE)
endif()
