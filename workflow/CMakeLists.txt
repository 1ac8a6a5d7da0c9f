# The workflow library: runs and their files, sweeps, ensembles and their statistics, the report's
# checks and figures' data, the studies. It sits above sim/, render/ and analysis/ and below app/,
# which keeps only the command line; the tests link it directly.
add_library(rootdem_workflow STATIC
  analysis_bench.cpp
  analyze_images.cpp
  blowup_probe.cpp
  dem_bench.cpp
  ensemble_stats.cpp
  flexibility_fit.cpp
  force_figure_data.cpp
  force_figures.cpp
  machine_info.cpp
  memory_reuse.cpp
  pareto.cpp
  penetration_trend.cpp
  penetrometer_simulate.cpp
  render_bench.cpp
  report_calibration.cpp
  report_checks.cpp
  report_ensemble.cpp
  report_figures.cpp
  report_html.cpp
  report_job.cpp
  report_measure.cpp
  report_options.cpp
  report_penetrometer.cpp
  report_provenance.cpp
  rerender_run.cpp
  root_checks.cpp
  root_geometry.cpp
  root_measure.cpp
  run_files.cpp
  run_frames.cpp
  run_lock.cpp
  run_summary.cpp
  sample_stats.cpp
  scene_stability.cpp
  side_by_side.cpp
  simulate_run.cpp
  study_degradation.cpp
  study_flexibility.cpp
  study_options.cpp
  study_speed_accuracy.cpp
  study_stability.cpp
  sweep_guard.cpp
  sweep_plan.cpp
  sweep_runner.cpp
  sweep_runner_cores.cpp
  sweep_table.cpp
)
target_link_libraries(rootdem_workflow PUBLIC rootdem_sim rootdem_render rootdem_render_movie rootdem_analysis
                      nlohmann_json::nlohmann_json GSL::gsl)
target_link_libraries(rootdem_workflow PRIVATE CLI11::CLI11)  # its version, in the report's provenance
if(ROOTDEM_HAVE_MPI)
  target_compile_definitions(rootdem_workflow PRIVATE ROOTDEM_HAVE_MPI=1)
  target_link_libraries(rootdem_workflow PUBLIC MPI::MPI_CXX)
endif()
# The flexibility and speed-accuracy studies name their runs, points and scales alike, each in its
# own file's anonymous namespace: one of them is compiled on its own in a unity build.
set_source_files_properties(study_flexibility.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
