# bagnold: multiscale DEM-to-continuum toolkit for granular flows.
#
# Layout (fixed by the design):
#   dem/             DEM engine (library bagnold_dem, no deal.II), command-line layer, `bagnold` executable
#   homogenization/  stresses, statistics of time series (library bagnold_homogenization)
#   fitting/         closure laws shared by fitting and continuum (header-only bagnold_fitting; Ceres fits later)
#   continuum/       deal.II continuum solver
#   studies/         parameter files, drivers and plotting for sweeps, benchmarks and figure reproductions
#   tests/           GoogleTest suites, labelled unit / invariants / validation
cmake_minimum_required(VERSION 3.25)
project(bagnold VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The force loop is the hot path: let the compiler use the host's vector units. Switch off to build
# a binary that runs on other processors.
option(BAGNOLD_NATIVE "Compile with -march=native" ON)
if(BAGNOLD_NATIVE)
  add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-march=native>)
endif()
add_compile_options($<$<COMPILE_LANGUAGE:CXX>:-Wall> $<$<COMPILE_LANGUAGE:CXX>:-Wextra>)

# AddressSanitizer + UndefinedBehaviorSanitizer build (.ci/sanitize, in its own folder build-asan):
# every report aborts the test that hit it. The deal.II continuum is left out: deal.II, Trilinos and
# PETSc are not built with the sanitizers, and a sanitized solve would take minutes.
option(BAGNOLD_SANITIZE "Build with -fsanitize=address,undefined, without the deal.II parts" OFF)
if(BAGNOLD_SANITIZE)
  # -g1 (line tables) overrides the build type's -g: the reports' stack traces need only files and
  # lines, and full debug info costs compile time and memory in every translation unit.
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -g1)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

# ---- dependencies: all Debian packages (see .ci/setup) ----
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(GSL REQUIRED)
find_package(GTest REQUIRED)
# nlohmann-json: a well-kept header-only JSON library for closure.json and per-run summaries; a
# hand-written JSON reader with the same checks would be more code than its users.
find_package(nlohmann_json 3.10 REQUIRED)
if(NOT BAGNOLD_SANITIZE)
  find_package(deal.II 9.4 REQUIRED HINTS /usr/share/cmake/deal.II)
endif()
include(cmake/BagnoldHDF5.cmake)   # the Open MPI flavour that deal.II links: bagnold::hdf5

# Version and git hash for provenance attributes in every output file.
include(cmake/BagnoldVersion.cmake)

enable_testing()
add_subdirectory(dem)
add_subdirectory(homogenization)
add_subdirectory(fitting)
add_subdirectory(continuum)  # its deal.II parts only without BAGNOLD_SANITIZE
add_subdirectory(studies)
add_subdirectory(tests)
