# Mutation fuzzing of the parameter layer of every subcommand (parameter_fuzzer.cpp: shear-cell, sweep,
# dem, fit, chute, hopper; the continuum's parameters without deal.II), seeded with
# the prm files of studies/ and tests/. 500 inputs in the default run (label unit, seconds); the
# 10^4-input run has label fuzz (README: ctest -L fuzz).
add_library(bagnold_fuzz_harness STATIC fuzz_harness.cpp)
add_executable(parameter_fuzzer parameter_fuzzer.cpp)
target_link_libraries(parameter_fuzzer PRIVATE bagnold_app_io bagnold_fit_app bagnold_continuum_parameters
                      bagnold_fuzz_harness)
set(fuzz_seeds ${CMAKE_SOURCE_DIR}/studies ${CMAKE_SOURCE_DIR}/tests)
add_test(NAME fuzz.parameters COMMAND parameter_fuzzer --inputs 500 --seed 1 ${fuzz_seeds})
set_tests_properties(fuzz.parameters PROPERTIES LABELS unit TIMEOUT 300)
add_test(NAME fuzz.parameters_10k COMMAND parameter_fuzzer --inputs 10000 --seed 2 ${fuzz_seeds})
set_tests_properties(fuzz.parameters_10k PROPERTIES LABELS fuzz TIMEOUT 3600)

# Mutation fuzzing of the STL reader and the mesh wall (stl_fuzzer.cpp) on ASCII and binary seeds it
# writes itself: 500 inputs in the default run (label unit), 10^4 with label fuzz.
add_executable(stl_fuzzer stl_fuzzer.cpp)
target_link_libraries(stl_fuzzer PRIVATE bagnold_dem bagnold_fuzz_harness)
add_test(NAME fuzz.stl COMMAND stl_fuzzer --inputs 500 --seed 1)
set_tests_properties(fuzz.stl PROPERTIES LABELS unit TIMEOUT 300)
add_test(NAME fuzz.stl_10k COMMAND stl_fuzzer --inputs 10000 --seed 2)
set_tests_properties(fuzz.stl_10k PROPERTIES LABELS fuzz TIMEOUT 3600)
