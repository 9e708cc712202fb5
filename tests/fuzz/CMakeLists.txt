# libFuzzer targets (TWBMR_FUZZ=ON, clang only): the job parser and the log
# reader. scripts/fuzz.sh builds and runs them for a bounded time.
foreach(target job_parser_fuzz log_reader_fuzz)
  add_executable(${target} ${target}.cc)
  target_link_libraries(${target} PRIVATE twbmr::io)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  twbmr_target_defaults(${target})
endforeach()
