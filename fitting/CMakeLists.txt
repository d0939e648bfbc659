# Closure laws as scalar-templated headers, shared by the fits (Ceres autodiff) and the continuum
# solver; the closure.json file that carries a fitted law from one to the other; the Ceres fits of
# those laws to sweep tables (fit.h) and the `bagnold fit` command layer (app/).
# muParser (Debian libmuparser-dev, a dependency of libdeal.ii-dev, which is built with it): the
# expression law's parser, so users fit forms we did not write without a parser of our own.
find_path(BAGNOLD_MUPARSER_INCLUDE_DIR muParser.h REQUIRED)
find_library(BAGNOLD_MUPARSER_LIBRARY NAMES muparser REQUIRED)
add_library(bagnold_fitting src/closure_file.cpp src/closure_validity.cpp src/data_table.cpp src/fit.cpp src/laws.cpp)
target_include_directories(bagnold_fitting PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(bagnold_fitting SYSTEM PRIVATE ${BAGNOLD_MUPARSER_INCLUDE_DIR})
target_link_libraries(bagnold_fitting PUBLIC Ceres::ceres Eigen3::Eigen
                      PRIVATE nlohmann_json::nlohmann_json ${BAGNOLD_MUPARSER_LIBRARY})

add_subdirectory(app)
