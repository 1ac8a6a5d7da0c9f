# tests for the file formats of states: snapshots (.snap v1 and v2), LAMMPS data files (and a real
# `lmp` read_data/write_data round trip when LAMMPS is installed), VTK XML PolyData and CSV, the
# snapshot's forces taken from small worlds, and a bed imported from a LAMMPS data file.
rootdem_gtest_suite(format_tests SOURCE_DIR LABELS formats TIMEOUT 120 LIBS rootdem_test_worlds SOURCES
  test_bed_import.cpp
  test_chain_load.cpp
  test_export_csv.cpp
  test_export_run.cpp
  test_lammps_data.cpp
  test_lammps_roundtrip.cpp
  test_snapshot_build.cpp
  test_snapshot_format.cpp
  snapshot_equality.cpp
  test_vtp.cpp
)
