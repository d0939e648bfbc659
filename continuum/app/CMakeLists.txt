# The chute command of the `bagnold` executable (declared in dem/app): parameters, run and summary.h5.
add_library(bagnold_chute_command chute_command.cpp)
target_include_directories(bagnold_chute_command PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bagnold_chute_command PUBLIC bagnold_continuum bagnold_app_io bagnold_cli)
target_link_libraries(bagnold PRIVATE bagnold_chute_command)
