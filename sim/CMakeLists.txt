# rootdem_sim: the 2D DEM (soil disks, walls, root chain). No GL, no OpenCV.
add_library(rootdem_sim STATIC
  bed_cache.cpp
  bed_import.cpp
  cell_grid.cpp
  chain_load.cpp
  integrator.cpp
  pair_kernel.cpp
  pair_list.cpp
  particles.cpp
  penetrometer_io.cpp
  penetrometer_probe.cpp
  penetrometer_run.cpp
  root_forces.cpp
  root_model.cpp
  root_state_io.cpp
  runtime_guard.cpp
  scene.cpp
  scene_toml.cpp
  simulation.cpp
  simulation_import.cpp
  sleep.cpp
  export_csv.cpp
  export_lammps.cpp
  export_run.cpp
  export_vtp.cpp
  lammps_data.cpp
  snapshot_build.cpp
  snapshot_io.cpp
  soil_generation.cpp
  species.cpp
  stability.cpp
  world.cpp
  world_forces.cpp
  world_observables.cpp
  world_state_io.cpp
  world_timers.cpp
)
target_include_directories(rootdem_sim PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rootdem_sim PUBLIC rootdem_common Eigen3::Eigen OpenMP::OpenMP_CXX GSL::gsl
                      tomlplusplus::tomlplusplus ZLIB::ZLIB pugixml::pugixml)
target_compile_options(rootdem_sim PRIVATE $<$<CONFIG:Release>:-O3>)
