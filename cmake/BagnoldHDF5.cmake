# HDF5: deal.II on Debian links libhdf5_openmpi, so every target of ours links that same flavour;
# two HDF5 libraries in one process corrupt each other's global state. FindHDF5 would pick the
# serial one first, so the Open MPI flavour is located directly.
find_path(BAGNOLD_HDF5_INCLUDE_DIR hdf5.h
  PATHS /usr/include/hdf5/openmpi NO_DEFAULT_PATH REQUIRED)
find_library(BAGNOLD_HDF5_LIBRARY NAMES hdf5_openmpi hdf5
  PATHS /usr/lib/x86_64-linux-gnu /usr/lib/x86_64-linux-gnu/hdf5/openmpi/lib
        /usr/lib/x86_64-linux-gnu/hdf5/openmpi NO_DEFAULT_PATH REQUIRED)
add_library(bagnold_hdf5 INTERFACE)
target_include_directories(bagnold_hdf5 SYSTEM INTERFACE ${BAGNOLD_HDF5_INCLUDE_DIR})
target_link_libraries(bagnold_hdf5 INTERFACE ${BAGNOLD_HDF5_LIBRARY} MPI::MPI_C)
add_library(bagnold::hdf5 ALIAS bagnold_hdf5)
message(STATUS "HDF5 (Open MPI flavour): ${BAGNOLD_HDF5_LIBRARY}")
