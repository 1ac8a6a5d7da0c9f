add_executable(sim_tests
  test_bed_cache.cpp
  test_contact_law.cpp
  test_energy.cpp
  test_fuzz_findings.cpp
  test_golden_deposition.cpp
  test_pair_list.cpp
  test_penetrometer.cpp
  test_resting_and_incline.cpp
  test_root_bending.cpp
  test_root_ledger.cpp
  test_root_model.cpp
  test_runtime_guard.cpp
  test_scene_toml.cpp
  test_shear_history.cpp
  test_simulation_resume.cpp
  test_stability.cpp
  test_two_disk_collision.cpp
  bed_folder.cpp
  sim_scenes.cpp
)
target_link_libraries(sim_tests PRIVATE rootdem_test_worlds GTest::gtest_main)
target_compile_definitions(sim_tests PRIVATE ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(sim_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

# The paired equivalence test of sleeping soil (8 packings): label "ensemble", run by the Release
# preset only (CMakePresets.json excludes the label from the sanitizer run).
add_executable(sim_ensemble_tests test_sleeping_equivalence.cpp)
target_link_libraries(sim_ensemble_tests PRIVATE rootdem_test_worlds GTest::gtest_main)
target_compile_definitions(sim_ensemble_tests PRIVATE ROOTDEM_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
gtest_discover_tests(sim_ensemble_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600 LABELS ensemble)
