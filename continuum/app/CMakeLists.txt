# The chute command: parameters, run and summary.h5, in the executable bagnold-chute, which
# `bagnold chute` runs (dem/app/bagnold.cpp) so that the DEM commands do not load deal.II.
add_library(bagnold_chute_command chute_command.cpp)
target_include_directories(bagnold_chute_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bagnold_chute_command PUBLIC bagnold_continuum bagnold_app_io bagnold_cli)
add_executable(bagnold-chute bagnold_chute.cpp)
target_link_libraries(bagnold-chute PRIVATE bagnold_chute_command)
set_target_properties(bagnold-chute PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(bagnold bagnold-chute)
