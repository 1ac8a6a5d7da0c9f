rootdem_gtest_suite(sim_tests SOURCE_DIR TIMEOUT 300 LIBS rootdem_test_worlds SOURCES
  test_bed_cache.cpp
  test_bed_rest.cpp
  test_contact_law.cpp
  test_energy.cpp
  test_fuzz_findings.cpp
  test_golden_deposition.cpp
  test_pair_kernel.cpp
  test_pair_list.cpp
  test_multirate.cpp
  test_rebuild_trigger.cpp
  test_skin_rule.cpp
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

# The paired equivalence test of sleeping soil (8 packings): label "ensemble", run by the Release
# preset only (CMakePresets.json excludes the label from the sanitizer run).
rootdem_gtest_suite(sim_ensemble_tests SOURCE_DIR TIMEOUT 600 LABELS ensemble LIBS rootdem_test_worlds
                    SOURCES test_sleeping_equivalence.cpp)
