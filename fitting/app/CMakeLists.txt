# The `bagnold fit` command layer: sweep-table reader (HDF5 C API and CSV), the command itself,
# its report and plot script. Linked into the `bagnold` executable from here, so the executable's
# own CMakeLists stays untouched.
add_library(bagnold_fit_app STATIC fit_command.cpp sweep_table_reader.cpp sha256.cpp)
target_include_directories(bagnold_fit_app PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(bagnold_fit_app PUBLIC bagnold_fitting bagnold_cli bagnold::hdf5 PRIVATE GSL::gsl)
target_link_libraries(bagnold PRIVATE bagnold_fit_app)
