# Closure laws as scalar-templated headers, shared by the fits (Ceres autodiff) and the continuum
# solver. Header-only for now; the Ceres fitting library joins it with the sweep/fit issue.
add_library(bagnold_fitting INTERFACE)
target_include_directories(bagnold_fitting INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/include)
