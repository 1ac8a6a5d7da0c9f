# rootdem_render: OSMesa off-screen drawing of snapshots. Knows sim only through sim/snapshot.hpp.
# Only the OpenCV modules it uses are linked: every extra one (videoio brings FFmpeg and GStreamer)
# adds start-up time to each process, and the test suite starts one per test case.
add_library(rootdem_render STATIC
  colour_map.cpp
  disk_instances.cpp
  force_legend.cpp
  force_view.cpp
  frame_files.cpp
  frame_renderer.cpp
  gl_api.cpp
  gl_program.cpp
  image_geometry.cpp
  osmesa_context.cpp
  photo_annotations.cpp
  photo_palette.cpp
  pixel_layout.cpp
  png_file.cpp
  render_options.cpp
  render_target.cpp
  segment_batch.cpp
  sprite_program.cpp
  synthetic_bed.cpp
)
target_include_directories(rootdem_render PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(rootdem_render PUBLIC rootdem_common rootdem_sim PkgConfig::OSMESA
                      opencv_core opencv_imgproc opencv_imgcodecs)
target_compile_options(rootdem_render PRIVATE $<$<CONFIG:Release>:-O3>)

# The growth movie, apart because it needs OpenCV's video I/O.
add_library(rootdem_render_movie STATIC
  movie_writer.cpp
)
target_link_libraries(rootdem_render_movie PUBLIC rootdem_render opencv_videoio)
