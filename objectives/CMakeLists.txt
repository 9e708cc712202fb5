# The functions being minimised: run metrics, tuning costs, and the
# identification residuals (header templates) with their smoothing filter.
add_library(twbmr_objectives metrics.cc cost.cc objective.cc savitzky_golay.cc wheel_torques.cc log_data.cc)
add_library(twbmr::objectives ALIAS twbmr_objectives)
target_link_libraries(twbmr_objectives PUBLIC twbmr::core PRIVATE fmt::fmt)
twbmr_target_defaults(twbmr_objectives)
