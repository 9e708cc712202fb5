# The staged search: screening, NLopt's and pagmo's optimizers from several
# starts in lockstep, their costs through the batch evaluator; checkpoints and
# the files a tuning run leaves.
add_library(twbmr_tuner search_space.cc searcher.cc cost_broker.cc screening.cc nlopt_search.cc pagmo_search.cc tuner.cc
  checkpoint.cc tune_files.cc stage_variants.cc stage_outcome.cc stage_steps.cc)
add_library(twbmr::tuner ALIAS twbmr_tuner)
target_link_libraries(twbmr_tuner PUBLIC twbmr::io twbmr::batch NLopt::nlopt PRIVATE Pagmo::pagmo fmt::fmt)
twbmr_target_defaults(twbmr_tuner)
