# The batch evaluator: independent tasks (costs of candidates, Monte-Carlo
# runs, designs) spread over workers, results in input order.
add_library(twbmr_batch batch_evaluator.cc cost_batch.cc)
add_library(twbmr::batch ALIAS twbmr_batch)
target_link_libraries(twbmr_batch PUBLIC twbmr::objectives PRIVATE OpenMP::OpenMP_CXX)
twbmr_target_defaults(twbmr_batch)
