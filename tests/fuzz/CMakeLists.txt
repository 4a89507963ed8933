# libFuzzer targets for the two parsers of user files (ONLAB_FUZZ=ON, clang): each links only the
# parser's sources, no GL. scripts/fuzz runs them for a bounded time on a copy of corpus/.
add_library(onlab_fuzz_csv_parser STATIC
  ${PROJECT_SOURCE_DIR}/app/cli/csv.cpp
  ${PROJECT_SOURCE_DIR}/app/base/parse.cpp
  ${PROJECT_SOURCE_DIR}/app/base/format.cpp # parse.cpp's and csv.cpp's numbers in text
  ${PROJECT_SOURCE_DIR}/app/base/files.cpp # csv.cpp's checked standard output
  ${PROJECT_SOURCE_DIR}/app/base/fd.cpp)
add_library(onlab_fuzz_scene_parser STATIC
  ${PROJECT_SOURCE_DIR}/app/scene/scene_file.cpp
  ${PROJECT_SOURCE_DIR}/app/base/parse.cpp
  ${PROJECT_SOURCE_DIR}/app/base/format.cpp
  ${PROJECT_SOURCE_DIR}/app/base/files.cpp
  ${PROJECT_SOURCE_DIR}/app/base/fd.cpp
  ${PROJECT_SOURCE_DIR}/app/scene/scene.cpp
  ${PROJECT_SOURCE_DIR}/app/brdf/models.cpp)
foreach(lib onlab_fuzz_csv_parser onlab_fuzz_scene_parser)
  target_include_directories(${lib} PUBLIC ${PROJECT_SOURCE_DIR}/app ${PROJECT_SOURCE_DIR})
  # The parsers instrumented for coverage; the headers they include need no library.
  target_compile_options(${lib} PUBLIC -fsanitize=fuzzer-no-link,address,undefined
                         -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_compile_definitions(${lib} PUBLIC GLM_FORCE_XYZW_ONLY
    ONLAB_SOURCE_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
  target_link_libraries(${lib} PUBLIC glm::glm nlohmann_json::nlohmann_json)
endforeach()

foreach(target csv scene)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE onlab_fuzz_${target}_parser)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
endforeach()
