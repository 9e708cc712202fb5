# The simulation core. The lanes' code (lane_kernel.cc) is compiled once per
# x86 instruction set, each into its own namespace; lanes.cc picks at run time
# the widest one the processor has (Highway's detection).
# TWBMR_LANE_SETS (a cache variable) may leave out avx2 or avx3 (the
# sanitizer builds leave out avx3, which their machine does not run);
# baseline is always built, the fallback of every other processor.
set(TWBMR_LANE_SETS "baseline;avx2;avx3" CACHE STRING "Instruction sets the lanes' code is compiled for")
if(NOT "baseline" IN_LIST TWBMR_LANE_SETS)
  list(PREPEND TWBMR_LANE_SETS baseline)
endif()
set(TWBMR_LANE_FLAGS_baseline "")
set(TWBMR_LANE_FLAGS_avx2 -mavx2 -mfma -mbmi -mbmi2 -mf16c -mlzcnt -mpclmul -maes -msse4.2 -mpopcnt)
set(TWBMR_LANE_FLAGS_avx3 ${TWBMR_LANE_FLAGS_avx2} -mavx512f -mavx512vl -mavx512dq -mavx512bw)
set(TWBMR_LANE_OBJECTS "")
foreach(set_name IN LISTS TWBMR_LANE_SETS)
  add_library(twbmr_lanes_${set_name} OBJECT lane_kernel.cc)
  target_include_directories(twbmr_lanes_${set_name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(twbmr_lanes_${set_name} PRIVATE Eigen3::Eigen hwy::hwy)
  target_compile_definitions(twbmr_lanes_${set_name} PRIVATE TWBMR_LANE_NS=lanes_${set_name})
  if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
    target_compile_options(twbmr_lanes_${set_name} PRIVATE ${TWBMR_LANE_FLAGS_${set_name}})
  endif()
  twbmr_target_defaults(twbmr_lanes_${set_name})
  list(APPEND TWBMR_LANE_OBJECTS $<TARGET_OBJECTS:twbmr_lanes_${set_name}>)
endforeach()

add_library(twbmr_core controller_options.cc gains.cc lanes.cc run_metrics.cc simulator.cc uncertainty.cc ${TWBMR_LANE_OBJECTS})
add_library(twbmr::core ALIAS twbmr_core)
target_include_directories(twbmr_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(twbmr_core PUBLIC Eigen3::Eigen twbmr::base PRIVATE hwy::hwy fmt::fmt)
foreach(set_name IN LISTS TWBMR_LANE_SETS)
  string(TOUPPER ${set_name} upper)
  target_compile_definitions(twbmr_core PRIVATE TWBMR_LANES_${upper}=1)
endforeach()
twbmr_target_defaults(twbmr_core)
