# studies: measurements over the renderer, run in the context they are handed: bench, scaling,
# the LUT study, stability, the error table, compare.
add_library(onlab_studies STATIC bench.cpp bench_report.cpp check.cpp check_fit.cpp check_image.cpp
            check_report.cpp compare.cpp error_budget.cpp lut_study.cpp
            lut_study_full.cpp scaling.cpp spirv.cpp stability.cpp supersample.cpp timing.cpp)
onlab_layer(onlab_studies studies)
target_compile_definitions(onlab_studies PRIVATE
  ONLAB_SOURCE_ERROR_TABLE="${PROJECT_SOURCE_DIR}/docs/data/error-budget.json"
  ONLAB_SOURCE_LUT_STUDY_DIR="${PROJECT_SOURCE_DIR}/app/studies/lut_study")
target_link_libraries(onlab_studies PUBLIC onlab_render onlab_platform onlab_scene onlab_user
  onlab_gl onlab_lut onlab_brdf onlab_base PRIVATE nlohmann_json::nlohmann_json)
# The 16x-supersampled CPU frame (supersample.cpp), check's fit of sigma over the reference's
# values (check_fit.cpp) and its reciprocity probe, a map keyed by 5-tuples of doubles
# (check.cpp): at the coverage build's -O0 they were most of its test time (docs/testing.md,
# "Where the time goes"). Optimised in that build too; their lines and branches are still counted.
if(ONLAB_COVERAGE)
  set_source_files_properties(supersample.cpp check_fit.cpp check.cpp PROPERTIES
                              COMPILE_OPTIONS -O2)
endif()
