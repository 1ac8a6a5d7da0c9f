# Tests of the workflow library on its own: statistics and geometric measures against hand-computed
# values, the report's check rules, the studies' building blocks, run files and the sweep runner's
# decisions. (Tests that run the program as a user does are in tests/app.)
rootdem_gtest_suite(workflow_tests LABELS workflow TIMEOUT 300 LIBS rootdem_workflow rootdem_test_worlds SOURCES
  study_blowup_test.cpp
  study_flexibility_fit_test.cpp
  study_pareto_test.cpp
  test_dem_bench.cpp
  test_force_figures.cpp
  test_report_html.cpp
  test_report_pipeline_control.cpp
  test_report_stats.cpp
  test_root_measures.cpp
  test_run_files.cpp
  test_run_lock.cpp
  test_sample_stats.cpp
  test_sweep_cores.cpp
)
