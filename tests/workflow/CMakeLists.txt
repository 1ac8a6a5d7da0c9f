# Tests of the workflow library on its own: statistics and geometric measures against hand-computed
# values, the report's check rules, the studies' building blocks, run files and the sweep runner's
# decisions. (Tests that run the program as a user does are in tests/app.)
add_executable(workflow_tests
  study_blowup_test.cpp
  study_flexibility_fit_test.cpp
  study_pareto_test.cpp
  test_force_figures.cpp
  test_report_pipeline_control.cpp
  test_report_stats.cpp
  test_root_measures.cpp
  test_run_files.cpp
  test_run_lock.cpp
  test_sample_stats.cpp
  test_sweep_cores.cpp
)
target_link_libraries(workflow_tests PRIVATE rootdem_workflow rootdem_test_worlds GTest::gtest_main)
gtest_discover_tests(workflow_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS workflow TIMEOUT 300)
