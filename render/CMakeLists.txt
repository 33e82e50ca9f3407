# Offscreen rendering (OSMesa + MuJoCo's mjr), video encoding (libav*), figures (PLplot).

# Figures of a recorded run (PLplot, pngcairo). plot.cc also calls the C library (plgDevs),
# which plplot-c++.pc lists only as a private dependency.
pkg_check_modules(PLPLOT_C REQUIRED IMPORTED_TARGET plplot)
add_library(formation_plot plot.cc)
target_include_directories(formation_plot PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(formation_plot PUBLIC formation_core PRIVATE PkgConfig::PLPLOT
                      PkgConfig::PLPLOT_C)

# The demo video: MuJoCo's renderer on OSMesa (llvmpipe), frames encoded to H.264/MP4 in-process.
find_package(Threads REQUIRED)
add_library(formation_render
  fleet_renderer.cc
  frame_plan.cc
  image.cc
  osmesa_context.cc
  progress.cc
  render_video.cc
  synthetic_telemetry.cc
  video_encoder.cc
)
target_include_directories(formation_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(formation_render PUBLIC formation_core
                      PRIVATE PkgConfig::OSMESA PkgConfig::LIBAV Threads::Threads)

# The viewer (`formation view`): the video's renderer drawing a live flight into a GLFW window.
# Only build/formation links it (not the Python module). Its window-free parts (clock, camera,
# push, session, recording) are tested headless; the window under Xvfb (tests/view/).
add_library(formation_viewer
  viewer_camera.cc
  viewer_clock.cc
  viewer_controls.cc
  viewer_push.cc
  viewer_recording.cc
  viewer_session.cc
  viewer_window.cc
)
target_include_directories(formation_viewer PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(formation_viewer PUBLIC formation_render formation_core PRIVATE glfw)
