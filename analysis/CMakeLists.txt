# rootdem_analysis: root image measurement (OpenCV + GSL). Knows nothing of the simulator.
add_library(rootdem_analysis STATIC
  analyze.cpp
  architecture_rsml.cpp
  box_count.cpp
  box_dimension.cpp
  components.cpp
  degrade.cpp
  disc_marker.cpp
  distance_map.cpp
  exact_fractals.cpp
  illumination.cpp
  green_tissue.cpp
  image_header.cpp
  image_io.cpp
  koch_curve.cpp
  label_detector.cpp
  line_filter.cpp
  line_fit.cpp
  loglog_plot.cpp
  mask_holes.cpp
  measurement_json.cpp
  object_filter.cpp
  overlay.cpp
  photo_feature.cpp
  polarity.cpp
  removal_reason.cpp
  root_architecture.cpp
  root_traits.cpp
  rsml_trace.cpp
  rsml_writer.cpp
  seed_detector.cpp
  segmentation.cpp
  skeleton.cpp
  solid_objects.cpp
  stem_detector.cpp
  skeleton_metrics.cpp
  straight_edges.cpp
  thinning_tiles.cpp
  summary_csv.cpp
  threshold.cpp
  trace_agreement.cpp
)
target_include_directories(rootdem_analysis PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rootdem_analysis PUBLIC rootdem_common ${OpenCV_LIBS} GSL::gsl pugixml::pugixml
                      nlohmann_json::nlohmann_json)
target_compile_options(rootdem_analysis PRIVATE $<$<CONFIG:Release>:-O3>)
