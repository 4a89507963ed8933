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
# check's two with plain counter updates, as brdf/'s models (app/brdf/CMakeLists.txt): one thread
# runs a check's measurement.
if(ONLAB_COVERAGE)
  set_source_files_properties(supersample.cpp PROPERTIES COMPILE_OPTIONS -O2)
  set_source_files_properties(check_fit.cpp check.cpp PROPERTIES COMPILE_OPTIONS
                              "-O2;-fprofile-update=single")
endif()
# Use-after-return checking off in check's fit alone, as in brdf/ (app/brdf/CMakeLists.txt says
# why): its functions return values, never the address of a local.
if(ONLAB_SANITIZE)
  set_source_files_properties(check_fit.cpp PROPERTIES COMPILE_OPTIONS
                              --param=asan-use-after-return=0)
endif()
