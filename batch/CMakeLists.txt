# The batch evaluator: independent tasks (costs of candidates, Monte-Carlo
# runs, designs) spread over threads and, in an MPI job, over ranks; results
# in input order.
add_library(twbmr_batch batch_evaluator.cc cost_batch.cc processes.cc run_codec.cc striped_tasks.cc)
add_library(twbmr::batch ALIAS twbmr_batch)
target_link_libraries(twbmr_batch PUBLIC twbmr::objectives twbmr::base PRIVATE OpenMP::OpenMP_CXX fmt::fmt)
if(TWBMR_MPI)
  target_sources(twbmr_batch PRIVATE mpi_evaluator.cc)
  target_link_libraries(twbmr_batch PRIVATE MPI::MPI_CXX)
  target_compile_definitions(twbmr_batch PUBLIC TWBMR_MPI)
endif()
twbmr_target_defaults(twbmr_batch)
