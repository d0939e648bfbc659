# Homogenization: statistics of time series now; stresses, fabric and coarse graining join this
# library with their issues.
add_library(bagnold_homogenization STATIC
  src/time_series_statistics.cpp
  src/stress.cpp)
target_include_directories(bagnold_homogenization PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(bagnold_homogenization PUBLIC bagnold_dem)
