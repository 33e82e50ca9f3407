find_package(GTest REQUIRED)
include(GoogleTest)

# Linked into every test: a MuJoCo warning or error fails the test (mujoco_guard.h).
add_library(formation_mujoco_guard OBJECT mujoco_guard.cc)
target_link_libraries(formation_mujoco_guard PUBLIC mujoco::mujoco GTest::gtest)

# formation_add_test(NAME source.cc LIBS lib...): one test binary per module, run by CTest.
function(formation_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} formation_mujoco_guard GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORMATION_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endfunction()

formation_add_test(demand_test LIBS formation_core)
formation_add_test(graph_test LIBS formation_core)
formation_add_test(plot_test LIBS formation_plot)
formation_add_test(network_test LIBS formation_core)
formation_add_test(protocol_test LIBS formation_core)
formation_add_test(actuation_test LIBS formation_core)
formation_add_test(model_test LIBS formation_core)
formation_add_test(simulation_test LIBS formation_core)
formation_add_test(telemetry_test LIBS formation_core)
formation_add_test(cli_test LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_test formation)
formation_add_test(frame_plan_test LIBS formation_render)
formation_add_test(video_encoder_test LIBS formation_render)
formation_add_test(render_test LIBS formation_render)
formation_add_test(models_test)
formation_add_test(closed_loop_test LIBS formation_analysis)
formation_add_test(sdp_test LIBS formation_analysis)
formation_add_test(blas_threads_test LIBS formation_analysis)
formation_add_test(lmi_test LIBS formation_analysis)
formation_add_test(delay_margin_test LIBS formation_analysis)
formation_add_test(analyze_test LIBS formation_analysis)
formation_add_test(delay_verdict_test LIBS formation_analysis)
formation_add_test(small_gain_test LIBS formation_analysis)
# Issue 5, swappable fleets: shipped fleets fly, the generator, fleet and flag validation.
formation_add_test(fleets_test LIBS formation_analysis nlohmann_json::nlohmann_json)
add_dependencies(fleets_test formation)
formation_add_test(generate_test LIBS formation_core nlohmann_json::nlohmann_json)
add_dependencies(generate_test formation)
formation_add_test(physics_theory_test LIBS formation_analysis)
# Issue 4, gain design: NLP derivatives, start point, statuses, model surgery, the command.
formation_add_test(gain_design_test LIBS formation_design)
add_dependencies(gain_design_test formation)
# Issue 14: the loop's telemetry, bit for bit, against goldens recorded before its speed work.
formation_add_test(golden_telemetry_test LIBS formation_core)
