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

# The coverage stage (scripts/coverage): a Debug build with gcov's counters. Atomic counter
# updates, because the renderer and the studies run threads: plain ones race, and lose counts.
option(ONLAB_COVERAGE "Build with --coverage (gcov), for scripts/coverage" OFF)
if(ONLAB_COVERAGE)
  add_compile_options(--coverage -fprofile-update=atomic)
  add_link_options(--coverage)
  # base/isolate.cpp's child and base/watchdog.cpp end with _exit: they write their counts first.
  add_compile_definitions(ONLAB_COVERAGE_BUILD)
endif()

# GLM's types are shared across every layer's interface: one configuration for all of them.
add_compile_definitions(GLM_FORCE_XYZW_ONLY)

# onlab_layer(TARGET FOLDER): TARGET's headers are included as "FOLDER/x.h", through an include
# root of their own (a link to the folder), so that only code linking TARGET finds them: a file
# that includes a header of a layer its library does not link fails to compile.
function(onlab_layer target folder)
  set(root ${PROJECT_BINARY_DIR}/include/${target})
  file(MAKE_DIRECTORY ${root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR} ${root}/${folder} SYMBOLIC)
  target_include_directories(${target} PUBLIC ${root})
endfunction()

# One library per folder, bottom to top; each one's link line is what it may use (README, "How
# it is built").
add_subdirectory(app/base)
add_subdirectory(app/brdf)
add_subdirectory(lut)
add_subdirectory(app/gl)
add_subdirectory(app/user)
add_subdirectory(app/platform)
add_subdirectory(app/scene)
add_subdirectory(app/render)
add_subdirectory(app/truth)
add_subdirectory(app/studies)
add_subdirectory(app/ui)
add_subdirectory(app/cli)

add_executable(onlab app/main.cpp)
target_link_libraries(onlab PRIVATE onlab_cli)
# The binary in the build tree reads glsl/, scenes/ and docs/data/ from the source tree (no copy
# to go stale); an installed one reads its share/onlab/ (base/files.h, installed_or_source).

include(GNUInstallDirs)
install(TARGETS onlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY glsl scenes DESTINATION ${CMAKE_INSTALL_DATADIR}/onlab)
install(FILES docs/data/error-budget.json DESTINATION ${CMAKE_INSTALL_DATADIR}/onlab/data)
# The LUT study's shader variants (app/studies/lut_study.h), read over the installed glsl/.
install(DIRECTORY app/studies/lut_study/ DESTINATION ${CMAKE_INSTALL_DATADIR}/onlab/lut-study)

enable_testing()
add_subdirectory(tests)
