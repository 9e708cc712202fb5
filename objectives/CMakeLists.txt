add_library(twbmr_objectives metrics.cc cost.cc objective.cc)
add_library(twbmr::objectives ALIAS twbmr_objectives)
target_link_libraries(twbmr_objectives PUBLIC twbmr::core fmt::fmt)
twbmr_target_defaults(twbmr_objectives)
