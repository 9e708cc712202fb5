add_library(twbmr_tuner yaml_reader.cc job_reader.cc atomic_file.cc run_csv.cc)
add_library(twbmr::tuner ALIAS twbmr_tuner)
target_link_libraries(twbmr_tuner PUBLIC twbmr::objectives ${TWBMR_YAML_TARGET} fmt::fmt NLopt::nlopt Ceres::ceres OpenMP::OpenMP_CXX)
twbmr_target_defaults(twbmr_tuner)
