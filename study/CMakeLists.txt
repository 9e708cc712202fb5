# What the commands do, behind apps/' option parsing: tuning into a folder
# and over seeds, the comparison of controllers, sweeps of a stage (Pareto
# fronts, torque limits), pole-placement designs of the balancing loop, the
# benchmarks, Monte-Carlo verification and the export of a gain set.
add_library(twbmr_study sweep.cc poles.cc search_strategy.cc search_bench.cc benchmarks.cc tune_folder.cc tune_seeds.cc compare.cc export_run.cc robustness_run.cc check_run.cc identify_run.cc)
add_library(twbmr::study ALIAS twbmr_study)
target_link_libraries(twbmr_study PUBLIC twbmr::report twbmr::tuner twbmr::identify PRIVATE fmt::fmt)
twbmr_target_defaults(twbmr_study)
