# Identification of plant parameters from logs: the Ceres solve, covariance,
# identifiability, result files, and synthetic logs to try it on. The only
# library that links Ceres.
add_library(twbmr_identify identifier.cc fit_statistics.cc latency_profile.cc misfit.cc identify_result.cc synthetic_log.cc)
add_library(twbmr::identify ALIAS twbmr_identify)
target_link_libraries(twbmr_identify PUBLIC twbmr::io PRIVATE Ceres::ceres fmt::fmt)
twbmr_target_defaults(twbmr_identify)
