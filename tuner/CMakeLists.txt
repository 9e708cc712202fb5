# The staged search: NLopt multistarts in parallel (OpenMP), checkpoints, and
# the files a tuning run leaves.
add_library(twbmr_tuner search_space.cc nlopt_search.cc tuner.cc checkpoint.cc tune_files.cc)
add_library(twbmr::tuner ALIAS twbmr_tuner)
target_link_libraries(twbmr_tuner PUBLIC twbmr::io NLopt::nlopt PRIVATE OpenMP::OpenMP_CXX fmt::fmt)
twbmr_target_defaults(twbmr_tuner)
