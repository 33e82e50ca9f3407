# Benchmarks (never run by CTest; timing is reported, not asserted).

# The demo video's pipeline against bare mjr_render + mjr_readPixels.
add_executable(render_bench render_bench.cc)
target_link_libraries(render_bench PRIVATE formation_render CLI11::CLI11)
target_compile_definitions(render_bench PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Stability analysis: T_max searches (pentagon, 20-drone ring), exact margins.
add_executable(analysis_bench analysis_bench.cc)
target_link_libraries(analysis_bench PRIVATE formation_analysis)
# The reference systems and the pentagon graph, shared with the tests.
target_include_directories(analysis_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)

# Gain design (Ipopt) vs random search at equal wall time, and the hand-picked gains.
add_executable(design_bench design_bench.cc)
target_link_libraries(design_bench PRIVATE formation_design CLI11::CLI11)
target_compile_definitions(design_bench PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Start-up: MJCF parse + compile, fleet validation and mj_makeData, 5 to 1000 drones.
add_executable(startup_bench startup_bench.cc)
target_link_libraries(startup_bench PRIVATE formation_core CLI11::CLI11)
target_compile_definitions(startup_bench PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The closed loop against bare mj_step per fleet size, and start-up.
add_executable(sim_bench sim_bench.cc)
target_link_libraries(sim_bench PRIVATE formation_core CLI11::CLI11)
