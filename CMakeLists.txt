# onlab: an OpenGL 3.3 laboratory for the Oren-Nayar rough-diffuse reflectance model.
cmake_minimum_required(VERSION 3.25)
project(onlab VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# A configuration of its own for the parsers' fuzz targets (scripts/fuzz): clang's libFuzzer, and
# none of the GL, image or window libraries.
option(ONLAB_FUZZ "Build only the libFuzzer targets in tests/fuzz (needs clang)" OFF)
if(ONLAB_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ONLAB_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++): libFuzzer is "
                        "clang's; got ${CMAKE_CXX_COMPILER_ID}")
  endif()
  find_package(glm REQUIRED)
  find_package(nlohmann_json REQUIRED)
  add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)
  add_subdirectory(tests/fuzz)
  return()
endif()

find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# EGL is optional: without it the build goes on, and --platform egl says what is missing.
pkg_check_modules(EGL IMPORTED_TARGET egl)
find_package(GLEW REQUIRED)
find_package(glm REQUIRED)
# OpenImageIO through pkg-config: Debian 12's CMake config insists that every OIIO command-line
# tool (openimageio-tools, which pulls in Qt) and /usr/include/opencv4 exist.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
# Dear ImGui from Debian: libimgui.a with its GLFW and OpenGL3 backends.
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
find_package(CLI11 REQUIRED)
find_package(doctest REQUIRED)
find_package(nlohmann_json REQUIRED)

# Aggregates are initialised by their leading members on purpose (the rest keep their defaults).
add_compile_options(-Wall -Wextra -Wpedantic -Wno-missing-field-initializers)

# The CI's sanitizer stage (scripts/test): everything built with ASan and UBSan, any UB fatal.
# tests/CMakeLists.txt gives every test the runtime options and Mesa's leak suppressions.
option(ONLAB_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(ONLAB_SANITIZE)
  # -O1 -g1 (after the build type's flags, so they win): half the compile time of -O2 -g, and
  # still file:line in every report. GCC 12 with -fsanitize=address warns falsely that
  # std::function may be used uninitialised inside <regex> (shader_source.cpp, stability.cpp).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=undefined -O1 -g1 -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()

# Everything but main(): the tests link the same code the executable runs.
add_library(onlab_core STATIC
  app/brdf/albedo.cpp
  app/brdf/extremes.cpp
  app/brdf/models.cpp
  app/brdf/sampling.cpp
  app/cli/commands.cpp
  app/cli/csv.cpp
  app/cli/energy.cpp
  app/cli/files.cpp
  app/cli/options.cpp
  app/cli/scene_file.cpp
  app/platform/egl_context.cpp
  app/platform/glew_routing.cpp
  app/platform/headless.cpp
  app/platform/keep_loaded.cpp
  app/platform/glfw_window.cpp
  app/platform/osmesa_context.cpp
  app/render/bench.cpp
  app/render/error_budget.cpp
  app/render/eval_gl.cpp
  app/render/gl11.cpp
  app/render/gl_check.cpp
  app/render/grid.cpp
  app/render/image_io.cpp
  app/render/labels.cpp
  app/render/lut_study.cpp
  app/render/renderer.cpp
  app/render/report.cpp
  app/render/shader_source.cpp
  app/render/sphere_mesh.cpp
  app/render/stability.cpp
  app/truth/vcavity.cpp
  app/ui/demo.cpp
  lut/lut_texture.cpp
  lut/sin_tan_lut.cpp
)
target_include_directories(onlab_core PUBLIC app ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(onlab_core PUBLIC GLM_FORCE_XYZW_ONLY
  ONLAB_VERSION="${PROJECT_VERSION}"
  ONLAB_SOURCE_GLSL_DIR="${CMAKE_CURRENT_SOURCE_DIR}/glsl"
  ONLAB_SOURCE_SCENES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenes"
  ONLAB_SOURCE_ERROR_TABLE="${CMAKE_CURRENT_SOURCE_DIR}/docs/data/error-budget.json")
# Every GL call goes through a pointer loaded from the current platform (GLEW's, and
# render/gl11.h for the GL 1.1 ones), so the order of these libraries does not matter.
target_link_libraries(onlab_core PUBLIC PkgConfig::OSMESA GLEW::GLEW glm::glm
  PkgConfig::OIIO CLI11::CLI11 nlohmann_json::nlohmann_json
  PkgConfig::GLFW PkgConfig::IMGUI ${CMAKE_DL_LIBS})

if(ONLAB_SANITIZE)
  set_source_files_properties(app/platform/keep_loaded.cpp PROPERTIES
                              COMPILE_DEFINITIONS ONLAB_SANITIZE)
endif()

if(EGL_FOUND)
  target_link_libraries(onlab_core PUBLIC PkgConfig::EGL)
  target_compile_definitions(onlab_core PUBLIC ONLAB_HAVE_EGL)
else()
  message(STATUS "EGL not found: onlab is built without --platform egl")
endif()

add_executable(onlab app/main.cpp)
target_link_libraries(onlab PRIVATE onlab_core)
# The glsl and scenes directories and the error table travel beside the binary: the defaults it
# finds. Copied on every build (cheap), so that an edited shader or scene is never stale there.
add_custom_target(onlab_runtime_files ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/glsl
          ${CMAKE_CURRENT_BINARY_DIR}/glsl
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_CURRENT_SOURCE_DIR}/scenes
          ${CMAKE_CURRENT_BINARY_DIR}/scenes
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/docs/data/error-budget.json
          ${CMAKE_CURRENT_BINARY_DIR}/data/error-budget.json)
add_dependencies(onlab onlab_runtime_files)

include(GNUInstallDirs)
install(TARGETS onlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY glsl scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/onlab)
install(FILES docs/data/error-budget.json DESTINATION ${CMAKE_INSTALL_DATADIR}/onlab/data)

enable_testing()
add_subdirectory(tests)
