# The standard drone, models/drone.xml, compiled in (standard_drone.h); CMake re-reads it when it
# changes.
set(FORMATION_STANDARD_DRONE_CC ${CMAKE_CURRENT_BINARY_DIR}/standard_drone.cc)
include(standard_drone.cmake)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FORMATION_DRONE_XML})

# The core: model, network, protocol, actuation map, simulation loop, telemetry.
add_library(formation_core
  actuation.cc
  atomic_file.cc
  demand.cc
  drone_colours.cc
  fleet_generator.cc
  gains.cc
  graph.cc
  link.cc
  metrics.cc
  model.cc
  network.cc
  output_paths.cc
  parse.cc
  protocol.cc
  reports/command_reports.cc
  reports/run_report.cc
  scenario.cc
  simulation.cc
  telemetry.cc
  ${FORMATION_STANDARD_DRONE_CC}
)
target_include_directories(formation_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# FORMATION_DEMAND's messages name files relative to the repository.
target_compile_definitions(formation_core PRIVATE FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_link_libraries(formation_core PUBLIC mujoco::mujoco Eigen3::Eigen nlohmann_json::nlohmann_json)

add_subdirectory(analysis)
add_subdirectory(design)

# Parameter sweeps: cases, their rows and the append-only journal (sweep.h).
add_library(formation_sweep sweep.cc)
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
# The shipped fleets, found from any working directory (cli/flight_flags.h: ResolveModelPath).
target_compile_definitions(formation_cli PRIVATE
  FORMATION_SOURCE_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

# The command line: build/formation.
add_executable(formation cli/main.cc)
target_link_libraries(formation PRIVATE formation_cli)
set_target_properties(formation PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
include(GNUInstallDirs)
install(TARGETS formation RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/formation/models
        FILES_MATCHING PATTERN "*.xml")
