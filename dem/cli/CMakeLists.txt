# Command-line layer. For now the reader of deal.II-style parameter files, kept free of deal.II so
# that the DEM engine and the `bagnold` executable build without it.
add_library(bagnold_cli STATIC src/parameter_handler.cpp)
target_include_directories(bagnold_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(bagnold_cli PUBLIC cxx_std_20)
