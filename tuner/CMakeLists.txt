add_library(twbmr_tuner yaml_reader.cc job_reader.cc tuning_reader.cc search_space.cc interrupt.cc nlopt_search.cc tuner.cc atomic_file.cc run_csv.cc result_files.cc regression.cc report.cc gnuplot.cc
  checkpoint.cc identify_reader.cc log_data.cc synthetic_log.cc savitzky_golay.cc identifier.cc identify_result.cc identify_report.cc)
add_library(twbmr::tuner ALIAS twbmr_tuner)
target_link_libraries(twbmr_tuner PUBLIC twbmr::objectives ${TWBMR_YAML_TARGET} fmt::fmt NLopt::nlopt Ceres::ceres OpenMP::OpenMP_CXX)
twbmr_target_defaults(twbmr_tuner)
target_compile_definitions(twbmr_tuner PRIVATE TWBMR_VERSION="${PROJECT_VERSION}")
target_include_directories(twbmr_tuner SYSTEM PRIVATE ${TWBMR_FCCP_INCLUDE})
