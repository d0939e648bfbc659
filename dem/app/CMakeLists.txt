# The command-line layer: parameter declarations and parsing, result files, sweeps, and the
# `bagnold` executable. The shear-cell runner is a library so tests drive it with plain structs.
add_library(bagnold_shear_cell shear_cell.cpp shear_cell_averages.cpp shear_cell_microstructure.cpp dem_chute.cpp dem_scene.cpp dem_hopper.cpp)
target_include_directories(bagnold_shear_cell PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(bagnold_shear_cell PUBLIC bagnold_dem bagnold_homogenization bagnold_fitting)

add_library(bagnold_app_io hdf5_file.cpp narrow_phase_failure_output.cpp homogenization_output.cpp coarse_grained_output.cpp hdf5_reader.cpp durable_file.cpp checkpoint.cpp particle_snapshots.cpp
            shear_cell_output.cpp shear_cell_parameters.cpp microstructure_parameters.cpp shear_cell_command.cpp homogenize_command.cpp saved_snapshot.cpp sweep_definition.cpp
            sweep_table.cpp sweep_runner.cpp scene_advice.cpp shape_advice.cpp material_parameters.cpp output_folder.cpp
             dem_chute_parameters.cpp dem_chute_output.cpp dem_command.cpp dem_scene_parameters.cpp
             dem_scene_output.cpp shape_report.cpp particle_shape_parameters.cpp)
target_include_directories(bagnold_app_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(bagnold_app_io PUBLIC bagnold_shear_cell bagnold_cli bagnold::hdf5
                      PRIVATE nlohmann_json::nlohmann_json MPI::MPI_CXX)

add_executable(bagnold bagnold.cpp study_command.cpp)
target_compile_definitions(bagnold PRIVATE BAGNOLD_STUDIES_DIR="${CMAKE_SOURCE_DIR}/studies")
target_link_libraries(bagnold PRIVATE bagnold_app_io)
set_target_properties(bagnold PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
