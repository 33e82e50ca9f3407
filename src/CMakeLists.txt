# The standard drone, models/drone.xml, compiled in (fleet/standard_drone.h); CMake re-reads it when it
# changes.
set(FORMATION_STANDARD_DRONE_CC ${CMAKE_CURRENT_BINARY_DIR}/standard_drone.cc)
include(fleet/standard_drone.cmake)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FORMATION_DRONE_XML})

# The core: the fleet (its model), the network, the flight's stages, telemetry and run reports, on
# the small base (parsing, errors, checks, paths, files).
add_library(formation_core
  base/atomic_file.cc
  base/demand.cc
  base/format.cc
  base/output_paths.cc
  base/parse.cc
  fleet/drone_colours.cc
  fleet/fleet_generator.cc
  fleet/gains.cc
  fleet/graph.cc
  fleet/events.cc
  fleet/model.cc
  fleet/safety_spec.cc
  fleet/slot_assignment.cc
  flight/actuate.cc
  flight/actuation.cc
  flight/barrier_qp.cc
  flight/communicate.cc
  flight/continuous_reading.cc
  flight/events_stage.cc
  flight/flight_loop.cc
  flight/health_monitors.cc
  flight/island_model.cc
  flight/island_physics.cc
  flight/metric_monitors.cc
  flight/metrics.cc
  flight/packet_network.cc
  flight/physics.cc
  flight/protocol.cc
  flight/protocol_stage.cc
  flight/proximity.cc
  flight/pushes.cc
  flight/record.cc
  flight/safety.cc
  flight/scenario.cc
  flight/sense.cc
  flight/separation_monitor.cc
  flight/simulation.cc
  flight/telemetry.cc
  network/link.cc
  network/network.cc
  reports/command_reports.cc
  reports/run_report.cc
  ${FORMATION_STANDARD_DRONE_CC}
)
target_include_directories(formation_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(formation_core SYSTEM PRIVATE ${DLIB_INCLUDE_DIR})
# Build time: the heavy third-party headers parsed once per library, not once per file.
target_precompile_headers(formation_core PRIVATE
  <Eigen/Core> <mujoco/mujoco.h> <nlohmann/json.hpp> <string> <vector>)
# FORMATION_DEMAND's messages name files relative to the repository.
target_compile_definitions(formation_core PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(formation_core PUBLIC mujoco::mujoco Eigen3::Eigen nlohmann_json::nlohmann_json
                      TBB::tbb)

add_subdirectory(analysis)
add_subdirectory(design)

# Parameter sweeps: cases, their rows and the append-only journal (sweep/sweep.h).
add_library(formation_sweep sweep/sweep.cc)
target_link_libraries(formation_sweep PUBLIC formation_core formation_analysis)

# The command line's subcommands (flags -> library calls), a library so that the Python module
# (python/) runs the same flag parsing and model lookup as build/formation.
add_library(formation_cli
  cli/analyze_command.cc
  cli/commands.cc
  cli/design_command.cc
  cli/flight_flags.cc
  cli/generate_command.cc
  cli/plot_command.cc
  cli/render_command.cc
  cli/run_command.cc
  cli/sweep_command.cc
)
target_link_libraries(formation_cli PUBLIC formation_core formation_sweep formation_analysis
                      formation_design formation_plot formation_render CLI11::CLI11)
# CLI11 is header-only and heavy (about 20 s of the compiler per file that includes it): its
# nine files compile as two unity files, on a precompiled CLI11.
target_precompile_headers(formation_cli PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <Eigen/Core>)
set_target_properties(formation_cli PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 5)
# The shipped fleets, found from any working directory (cli/flight_flags.h: ResolveModelPath).
target_compile_definitions(formation_cli PRIVATE
  FORMATION_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

# The command line: build/formation.
add_executable(formation cli/main.cc cli/view_command.cc)
target_link_libraries(formation PRIVATE formation_cli formation_viewer)
set_target_properties(formation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
include(GNUInstallDirs)
install(TARGETS formation RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/formation/models
        FILES_MATCHING PATTERN "*.xml")
