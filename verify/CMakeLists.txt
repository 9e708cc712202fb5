# Verification of gain sets: the Monte-Carlo runs over uncertain plants
# (twbmr robustness) and the regression check of recorded costs and metrics
# (twbmr check). report/ presents what they find.
add_library(twbmr_verify robustness.cc regression.cc verdicts.cc export_check.cc tune_checks.cc nominal_runs.cc)
add_library(twbmr::verify ALIAS twbmr_verify)
target_link_libraries(twbmr_verify PUBLIC twbmr::io twbmr::batch PRIVATE fmt::fmt ${CMAKE_DL_LIBS})
twbmr_target_defaults(twbmr_verify)
