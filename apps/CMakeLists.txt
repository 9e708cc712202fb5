add_executable(twbmr main.cc simulate_command.cc bench_command.cc tune_command.cc compare_command.cc check_command.cc report_command.cc
  log_command.cc identify_command.cc sweep_command.cc poles_command.cc robustness_command.cc export_command.cc template_command.cc job_gains.cc)
target_link_libraries(twbmr PRIVATE twbmr::study twbmr::report twbmr::tuner twbmr::identify CLI11::CLI11 fmt::fmt OpenMP::OpenMP_CXX)
twbmr_target_defaults(twbmr)
# build/twbmr, where the README and the tests look for it.
set_target_properties(twbmr PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
