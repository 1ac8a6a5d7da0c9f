# The one command-line program: each subcommand parses its options in its own cmd_*.cpp, calls the
# workflow library (workflow/) and prints the outcome.
add_executable(rootdem
  main.cpp
  render_threads.cpp
  cmd_analyze.cpp
  cmd_bench.cpp
  cmd_bench_analysis.cpp
  cmd_bench_render.cpp
  cmd_check.cpp
  cmd_compare.cpp
  cmd_export.cpp
  cmd_render.cpp
  cmd_report.cpp
  cmd_simulate.cpp
  cmd_study.cpp
  cmd_sweep.cpp
)
target_link_libraries(rootdem PRIVATE rootdem_workflow CLI11::CLI11)
add_dependencies(rootdem rootdem_plot_scripts rootdem_scene_files)
