# Tests of the image-analysis library: exact fractals drawn by the tests, failure modes, and the
# real photographs when the photo folder is present ($ROOTDEM_PHOTOS_DIR or ../shared/data/photos).
rootdem_gtest_suite(rootdem_analysis_tests SOURCE_DIR LABELS analysis LIBS rootdem_analysis rootdem_test_support SOURCES
  analyze_test.cpp
  box_count_test.cpp
  box_dimension_test.cpp
  components_test.cpp
  centreline.cpp
  degrade_test.cpp
  distance_map_test.cpp
  image_io_test.cpp
  line_fit_test.cpp
  non_root_test.cpp
  photo_test.cpp
  root_architecture_test.cpp
  rsml_trace_test.cpp
  segmentation_test.cpp
  skeleton_test.cpp
  stem_detector_test.cpp
  thinning_tiles_test.cpp
  synthetic_photo.cpp
  synthetic_scene.cpp
  trace_agreement_test.cpp
)
target_compile_definitions(rootdem_analysis_tests PRIVATE
  ROOTDEM_DEFAULT_PHOTOS_DIR="${CMAKE_SOURCE_DIR}/../shared/data/photos")
