cmake_minimum_required(VERSION 3.18)
project(twbmr VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TWBMR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TWBMR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TWBMR_TSAN "Build with ThreadSanitizer" OFF)
option(TWBMR_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(TWBMR_PYTHON "Build the Python module (import twbmr) into build/python" ON)
option(TWBMR_MPI "Spread tune, sweep and robustness over MPI ranks (mpirun -np N build/twbmr ...)" ON)

set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED CONFIG)
find_package(NLopt REQUIRED CONFIG)
find_package(Pagmo REQUIRED CONFIG)
find_package(Ceres REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(OpenMP REQUIRED)
find_package(CLI11 REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
# Highway (Debian's libhwy-dev): the vectors and vectorised functions of the lanes.
find_package(hwy REQUIRED CONFIG)
# FFTW (Debian's libfftw3-dev) for the torque spectra of reports, through pkg-config.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
# fast-cpp-csv-parser (Debian's libfccp-dev) is header-only.
find_path(TWBMR_FCCP_INCLUDE libfccp/csv.h REQUIRED)
if(TWBMR_MPI)
  # Open MPI or MPICH from Debian (scripts/install_deps.sh installs Open MPI);
  # -DTWBMR_MPI=OFF builds the same binary for one process.
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "MPI not found: run scripts/install_deps.sh (libopenmpi-dev), or configure with -DTWBMR_MPI=OFF "
                        "for a build that runs in one process")
  endif()
endif()
if(TWBMR_PYTHON)
  # Debian's Python, where Debian's numpy, scipy and pytest are; pybind11
  # builds the module against it.
  find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 REQUIRED CONFIG)
  # The libraries go into a shared module too.
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

if(TWBMR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TWBMR_FUZZ needs clang (CXX=clang++)")
  endif()
  # Everything instrumented for coverage; the targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

if(TWBMR_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()

if(TWBMR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
  # Under ASan Eigen switches to its own aligned allocator, but Ceres (built
  # without it) allocates and frees Eigen storage with malloc/free; where the
  # linker hands Ceres our instantiation of an Eigen resize, a block made by
  # one is freed by the other. glibc's malloc is 16-byte aligned on x86-64, as
  # Eigen needs here, so keep Eigen on malloc as Ceres is.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

# The sanitizer builds at -O1 with line tables only: what the sanitizers
# advise for reports that keep every frame and line, and about half the
# compile time of RelWithDebInfo's -O2 -g (later options win).
if(TWBMR_SANITIZE OR TWBMR_TSAN OR TWBMR_FUZZ)
  add_compile_options(-O1 -g1)
endif()

# The yaml-cpp target is named yaml-cpp in 0.7 and yaml-cpp::yaml-cpp in 0.8.
if(TARGET yaml-cpp::yaml-cpp)
  set(TWBMR_YAML_TARGET yaml-cpp::yaml-cpp)
else()
  set(TWBMR_YAML_TARGET yaml-cpp)
endif()

include(cmake/TwbmrWarnings.cmake)

# One library per concern, each linking only what it uses; dependencies run
# one way: base, core -> objectives -> io -> tuner, identify -> report -> apps.
add_subdirectory(base)
add_subdirectory(core)
add_subdirectory(objectives)
add_subdirectory(batch)
add_subdirectory(job)
add_subdirectory(io)
add_subdirectory(tuner)
add_subdirectory(identify)
add_subdirectory(verify)
add_subdirectory(report)
add_subdirectory(study)
add_subdirectory(apps)
if(TWBMR_PYTHON)
  add_subdirectory(python)
endif()
if(TWBMR_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING AND TWBMR_BUILD_TESTS)
  find_package(GTest REQUIRED CONFIG)
  add_subdirectory(tests)
endif()
