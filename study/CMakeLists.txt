# Studies over the tuner and the simulator: sweeps of a stage (Pareto fronts,
# torque limits), pole-placement designs of the balancing loop, and the
# benchmark of search strategies.
add_library(twbmr_study sweep.cc poles.cc search_strategy.cc search_bench.cc benchmarks.cc tune_folder.cc tune_seeds.cc compare.cc)
add_library(twbmr::study ALIAS twbmr_study)
target_link_libraries(twbmr_study PUBLIC twbmr::report twbmr::tuner twbmr::identify PRIVATE fmt::fmt)
twbmr_target_defaults(twbmr_study)
