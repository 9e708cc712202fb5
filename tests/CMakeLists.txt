# Each test file is one executable, registered with ctest through gtest_discover_tests.
include(GoogleTest)

function(twbmr_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE twbmr::tuner GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TWBMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TWBMR_EXE="$<TARGET_FILE:twbmr>")
  twbmr_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

twbmr_test(plant_model_test core/plant_model_test.cc)
twbmr_test(sliding_terms_test core/sliding_terms_test.cc)
twbmr_test(simulator_test core/simulator_test.cc)
twbmr_test(sliding_linearisation_test core/sliding_linearisation_test.cc)
twbmr_test(job_reader_test tuner/job_reader_test.cc)
# Under the sanitizer build GCC 12 warns -Wmaybe-uninitialized inside
# libstdc++'s <regex> (std::function moves in its NFA), a false positive of
# that compiler; the test's own code is not involved.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(job_reader_test PRIVATE -Wno-maybe-uninitialized)
endif()
twbmr_test(cli_test apps/cli_test.cc)
add_dependencies(cli_test twbmr)
twbmr_test(tuner_test tuner/tuner_test.cc)
twbmr_test(identify_test tuner/identify_test.cc)
twbmr_test(bad_inputs_test apps/bad_inputs_test.cc)
add_dependencies(bad_inputs_test twbmr)
twbmr_test(identify_cli_test apps/identify_cli_test.cc)
add_dependencies(identify_cli_test twbmr)
twbmr_test(identify_residuals_test tuner/identify_residuals_test.cc)
