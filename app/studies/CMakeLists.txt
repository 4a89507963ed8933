# studies: measurements over the renderer, run in the context they are handed: bench, scaling,
# the LUT study, stability, the error table, compare.
add_library(onlab_studies STATIC bench.cpp bench_report.cpp check.cpp check_fit.cpp check_image.cpp
            check_report.cpp compare.cpp error_budget.cpp lut_study.cpp
            lut_study_full.cpp scaling.cpp spirv.cpp stability.cpp supersample.cpp timing.cpp)
onlab_layer(onlab_studies studies)
target_compile_definitions(onlab_studies PRIVATE
  ONLAB_SOURCE_ERROR_TABLE="${PROJECT_SOURCE_DIR}/docs/data/error-budget.json"
  ONLAB_SOURCE_LUT_STUDY_DIR="${PROJECT_SOURCE_DIR}/app/studies/lut_study")
target_link_libraries(onlab_studies PUBLIC onlab_render onlab_platform onlab_scene onlab_gl
  onlab_lut onlab_brdf onlab_base PRIVATE nlohmann_json::nlohmann_json)
# The 16x-supersampled CPU frame evaluates the double reference ~15 million times a model at
# 1280x720: at the coverage build's -O0 (GLM uninlined) that alone took bench's tests minutes.
# check's fit (check_fit.cpp) searches sigma over the reference's values the same way: 45 s a
# documented check at -O0. Both optimised in that build too; their lines and branches are still
# counted.
if(ONLAB_COVERAGE)
  set_source_files_properties(supersample.cpp check_fit.cpp PROPERTIES COMPILE_OPTIONS -O2)
endif()
