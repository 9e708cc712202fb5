# Each test file is one executable, registered with ctest through
# gtest_discover_tests, and links only the library it tests.
include(GoogleTest)

function(twbmr_test name library)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${library} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE
    TWBMR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    TWBMR_EXE="$<TARGET_FILE:twbmr>")
  twbmr_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endfunction()

# Tests of the command line run build/twbmr as a user would.
function(twbmr_cli_test name)
  twbmr_test(${name} ${TWBMR_YAML_TARGET} ${ARGN})
  add_dependencies(${name} twbmr)
endfunction()

twbmr_test(plant_model_test twbmr::core core/plant_model_test.cc)
twbmr_test(simulator_test twbmr::core core/simulator_test.cc)
twbmr_test(lanes_test twbmr::core core/lanes_test.cc)
twbmr_test(motor_test twbmr::objectives core/motor_test.cc)
twbmr_test(uncertainty_test twbmr::core core/uncertainty_test.cc)
twbmr_test(sliding_linearisation_test twbmr::objectives core/sliding_linearisation_test.cc)
twbmr_test(robust_cost_test twbmr::objectives objectives/robust_cost_test.cc)
twbmr_test(hard_requirement_test twbmr::objectives objectives/hard_requirement_test.cc)
twbmr_test(metrics_test twbmr::batch objectives/metrics_test.cc)
twbmr_test(golden_test twbmr::io io/golden_test.cc)
twbmr_test(job_reader_test twbmr::io io/job_reader_test.cc)
twbmr_test(job_reference_test twbmr::io io/job_reference_test.cc)
twbmr_test(yaml_writer_test twbmr::io io/yaml_writer_test.cc)
# Under the sanitizer build GCC 12 warns -Wmaybe-uninitialized inside
# libstdc++'s <regex> (std::function moves in its NFA), a false positive of
# that compiler; the test's own code is not involved.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(job_reader_test PRIVATE -Wno-maybe-uninitialized)
  target_compile_options(yaml_writer_test PRIVATE -Wno-maybe-uninitialized)
endif()
# The header `twbmr export --format cpp` writes, generated at build time and
# compiled into a test of its values.
set(TWBMR_EXPORTED_HEADER ${CMAKE_CURRENT_BINARY_DIR}/exported/exported_gains.h)
add_custom_command(OUTPUT ${TWBMR_EXPORTED_HEADER}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/exported
  COMMAND $<TARGET_FILE:twbmr> export tests/data/export/gains.yaml --job tests/data/export/job.yaml --format cpp
          --node exported --out ${TWBMR_EXPORTED_HEADER}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  DEPENDS twbmr ${PROJECT_SOURCE_DIR}/tests/data/export/gains.yaml ${PROJECT_SOURCE_DIR}/tests/data/export/job.yaml
  COMMENT "twbmr export --format cpp (tests/data/export)")
twbmr_test(export_header_test twbmr::io io/export_header_test.cc ${TWBMR_EXPORTED_HEADER})
target_include_directories(export_header_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
twbmr_test(export_c_test twbmr::verify verify/export_c_test.cc)
twbmr_test(batch_evaluator_test twbmr::io batch/batch_evaluator_test.cc)
target_link_libraries(batch_evaluator_test PRIVATE twbmr::batch)
twbmr_test(tuner_test twbmr::tuner tuner/tuner_test.cc)
twbmr_test(search_test twbmr::tuner tuner/search_test.cc)
twbmr_test(checkpoint_test twbmr::tuner tuner/checkpoint_test.cc)
twbmr_test(identify_test twbmr::identify identify/identify_test.cc)
twbmr_test(robot_log_test twbmr::identify identify/robot_log_test.cc)
twbmr_test(golden_log_test twbmr::identify identify/golden_log_test.cc)
twbmr_test(motor_identify_test twbmr::identify identify/motor_identify_test.cc)
target_link_libraries(golden_log_test PRIVATE yaml-cpp)
# Checks the residuals of objectives/ with Ceres' own differentiation.
twbmr_test(identify_residuals_test twbmr::identify identify/identify_residuals_test.cc)
target_link_libraries(identify_residuals_test PRIVATE Ceres::ceres)
twbmr_test(spectrum_test twbmr::report report/spectrum_test.cc)
twbmr_test(figures_test twbmr::report report/figures_test.cc)
twbmr_test(gnuplot_test twbmr::report report/gnuplot_test.cc)
twbmr_test(study_test twbmr::study study/study_test.cc)
twbmr_test(statistics_test twbmr::base base/statistics_test.cc)
twbmr_test(two_samples_test twbmr::base base/two_samples_test.cc)
twbmr_test(seeds_test twbmr::base base/seeds_test.cc)
twbmr_test(controller_options_test twbmr::core core/controller_options_test.cc)
twbmr_cli_test(cli_test apps/cli_simulate_test.cc apps/cli_bench_test.cc apps/cli_tune_test.cc apps/cli_check_test.cc
  apps/cli_report_test.cc)
# The exported header is compiled by the machine's C++ compiler, as firmware would.
target_compile_definitions(cli_test PRIVATE TWBMR_CXX="${CMAKE_CXX_COMPILER}")
twbmr_cli_test(bad_inputs_test apps/bad_inputs_test.cc)
# The corpus's lines are the test's parameters: a new line rebuilds the test,
# and so lists its cases for ctest again.
set_property(SOURCE apps/bad_inputs_test.cc APPEND PROPERTY OBJECT_DEPENDS
             ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/cases.txt ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs/hostile.txt)
twbmr_cli_test(identify_cli_test apps/identify_cli_test.cc)
twbmr_cli_test(search_cli_test apps/search_cli_test.cc)

# Every YAML file twbmr writes, read by PyYAML (Debian's python3-yaml).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME PyYaml.ReadsEveryFileTwbmrWritesWithNumbersAsNumbers
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/tests/python/yaml_files_test.py
                 $<TARGET_FILE:twbmr> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/pyyaml_work)

# An MPI job of 2 ranks writes the files of one process (tune, sweep,
# robustness), survives a dead rank in its checkpoint, and resumes across
# rank counts.
if(TWBMR_MPI)
  # The evaluator itself on 2 ranks (its own main starts MPI).
  add_executable(mpi_evaluator_test batch/mpi_evaluator_test.cc)
  target_link_libraries(mpi_evaluator_test PRIVATE twbmr::batch GTest::gtest)
  target_include_directories(mpi_evaluator_test PRIVATE ${PROJECT_SOURCE_DIR})
  twbmr_target_defaults(mpi_evaluator_test)
  add_test(NAME Mpi.EvaluatorOnTwoRanks
           COMMAND ${MPIEXEC_EXECUTABLE} --oversubscribe -np 2 $<TARGET_FILE:mpi_evaluator_test>)
  set_tests_properties(Mpi.EvaluatorOnTwoRanks PROPERTIES TIMEOUT 300
                       ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")
  add_test(NAME Mpi.TwoRanksWriteTheFilesOfOneProcess
           COMMAND bash ${PROJECT_SOURCE_DIR}/tests/mpi/same_files_test.sh $<TARGET_FILE:twbmr> ${MPIEXEC_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/mpi_work)
  set_tests_properties(Mpi.TwoRanksWriteTheFilesOfOneProcess PROPERTIES TIMEOUT 900)
endif()

# The Python module and `twbmr export`, tested from Python (pytest), and the
# notebook example run headless.
if(TWBMR_PYTHON)
  set(TWBMR_PYTHON_ENV "PYTHONPATH=${PROJECT_BINARY_DIR}/python:${PROJECT_SOURCE_DIR}/tests/python"
      "TWBMR_EXE=$<TARGET_FILE:twbmr>" "TWBMR_SOURCE=${PROJECT_SOURCE_DIR}" "MPLBACKEND=Agg")
  add_test(NAME Python.ModuleAndExport
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/tests/python/test_module.py
                   ${PROJECT_SOURCE_DIR}/tests/python/test_export.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(Python.ModuleAndExport PROPERTIES ENVIRONMENT "${TWBMR_PYTHON_ENV}" TIMEOUT 600)
  add_test(NAME Python.NotebookExampleRunsHeadless
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/python/tune_a_stage.py
                   --out ${CMAKE_CURRENT_BINARY_DIR}/example_out
           WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(Python.NotebookExampleRunsHeadless PROPERTIES ENVIRONMENT "${TWBMR_PYTHON_ENV}" TIMEOUT 600)
endif()
