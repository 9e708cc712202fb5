# What every concern above the model shares: the input-error type and the
# interrupt flag, the "did you mean" of messages, the progress line, starting
# a program without a shell. No external library.
add_library(twbmr_base interrupt.cc program.cc progress.cc spelling.cc two_samples.cc)
add_library(twbmr::base ALIAS twbmr_base)
target_include_directories(twbmr_base PUBLIC ${PROJECT_SOURCE_DIR})
twbmr_target_defaults(twbmr_base)
