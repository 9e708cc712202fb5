# One place for the flags every twbmr target shares.
function(twbmr_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # a*b+c is rounded twice everywhere: a fused multiply-add only where the
  # instruction set has one would make results depend on the build.
  target_compile_options(${target} PRIVATE -ffp-contract=off)
  # Eigen must not spawn its own threads inside our OpenMP regions.
  target_compile_definitions(${target} PUBLIC EIGEN_DONT_PARALLELIZE)
  # The version every result file and export records.
  target_compile_definitions(${target} PRIVATE TWBMR_VERSION="${PROJECT_VERSION}")
endfunction()
