find_package(GTest REQUIRED)
include(GoogleTest)

# Linked into every test: a MuJoCo warning or error fails the test (mujoco_guard.h).
add_library(formation_mujoco_guard OBJECT support/mujoco_guard.cc)
target_link_libraries(formation_mujoco_guard PUBLIC mujoco::mujoco GTest::gtest Eigen3::Eigen
                      nlohmann_json::nlohmann_json)
# The shared helpers: #include "support/....h".
target_include_directories(formation_mujoco_guard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# formation_add_test(FOLDER/NAME LIBS lib... [COST c]): the test binary NAME of FOLDER/NAME.cc, one
# per module, in the folder of the module it tests (src/FOLDER); run by CTest. COST: ctest -j2
# starts the costliest first, so that no long test runs alone at the end.
function(formation_add_test path)
  cmake_parse_arguments(ARG "" "COST" "LIBS" ${ARGN})
  if(NOT ARG_COST)
    set(ARG_COST 1)
  endif()
  get_filename_component(name ${path} NAME)
  add_executable(${name} ${path}.cc)
  # The heavy headers nearly every test includes, parsed once for all of them: the first test
  # precompiles them and the others reuse its header (same flags: executables, -fPIE).
  get_property(pch_owner GLOBAL PROPERTY FORMATION_TEST_PCH_OWNER)
  if(pch_owner)
    target_precompile_headers(${name} REUSE_FROM ${pch_owner})
  else()
    target_precompile_headers(${name} PRIVATE
      <gtest/gtest.h> <Eigen/Dense> <nlohmann/json.hpp> <mujoco/mujoco.h>
      <cmath> <filesystem> <fstream> <map> <sstream> <string> <vector>)
    set_property(GLOBAL PROPERTY FORMATION_TEST_PCH_OWNER ${name})
  endif()
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} formation_mujoco_guard GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FORMATION_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FORMATION_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 COST ${ARG_COST})
endfunction()

formation_add_test(base/demand_test LIBS formation_core)
formation_add_test(fleet/graph_test LIBS formation_core)
formation_add_test(render/plot_test LIBS formation_plot)
formation_add_test(network/network_test LIBS formation_core)
formation_add_test(network/link_test LIBS formation_core)
formation_add_test(flight/protocol_test LIBS formation_core)
formation_add_test(flight/actuation_test LIBS formation_core)
formation_add_test(fleet/model_test LIBS formation_core)
formation_add_test(flight/simulation_test LIBS formation_core)
formation_add_test(flight/flight_stages_test LIBS formation_core)
# Islands against the single model, bit for bit, for every shipped fleet; thread counts.
formation_add_test(flight/island_physics_test LIBS formation_core COST 30)
formation_add_test(flight/proximity_test LIBS formation_core)
formation_add_test(flight/safety_test LIBS formation_core COST 5)
formation_add_test(reports/run_report_test LIBS formation_core)
formation_add_test(flight/telemetry_test LIBS formation_core)
# Issue 26: a push written into xfrc_applied acts through the physics and is recorded.
formation_add_test(flight/pushes_test LIBS formation_core)
formation_add_test(cli/cli_test LIBS nlohmann_json::nlohmann_json)
add_dependencies(cli_test formation)
formation_add_test(render/frame_plan_test LIBS formation_render)
formation_add_test(render/video_encoder_test LIBS formation_render)
formation_add_test(render/render_test LIBS formation_render)
# Issue 26, the viewer without its window: clock, camera, push, session, recording, controls.
formation_add_test(render/viewer_test LIBS formation_viewer)
formation_add_test(fleet/models_test)
formation_add_test(analysis/closed_loop_test LIBS formation_analysis)
formation_add_test(analysis/sdp_test LIBS formation_analysis)
formation_add_test(analysis/blas_threads_test LIBS formation_analysis)
formation_add_test(analysis/lmi_test LIBS formation_analysis)
# Theorem 2 solved jointly for switching modes: one Lyapunov-Krasovskii functional for all.
formation_add_test(analysis/switching_lmi_test LIBS formation_analysis)
formation_add_test(analysis/delay_margin_test LIBS formation_analysis)
formation_add_test(analysis/analyze_test LIBS formation_analysis)
formation_add_test(analysis/delay_verdict_test LIBS formation_analysis)
formation_add_test(analysis/network_certificate_test LIBS formation_analysis)
formation_add_test(analysis/small_gain_test LIBS formation_analysis)
formation_add_test(flight/barrier_qp_test LIBS formation_analysis)
# Issue 5, swappable fleets: shipped fleets fly, the generator, fleet and flag validation.
formation_add_test(fleet/fleets_test LIBS formation_analysis nlohmann_json::nlohmann_json COST 50)
add_dependencies(fleets_test formation)
formation_add_test(fleet/slot_assignment_test LIBS formation_core)
# Issue 24: the event schedule, graph repair and modes; the fleet that changes in flight.
formation_add_test(fleet/events_test LIBS formation_core)
formation_add_test(flight/events_flight_test LIBS formation_analysis COST 30)
formation_add_test(fleet/generate_test LIBS formation_core nlohmann_json::nlohmann_json)
add_dependencies(generate_test formation)
formation_add_test(flight/physics_theory_test LIBS formation_analysis COST 100)
# Issue 4, gain design: NLP derivatives, start point, statuses, model surgery, the command.
formation_add_test(design/gain_design_test LIBS formation_design)
add_dependencies(gain_design_test formation)
# Issue 14: the loop's telemetry, bit for bit, against goldens recorded before its speed work.
formation_add_test(flight/golden_telemetry_test LIBS formation_core)
# Issue 13: sweeps (cases, ids, journal, thread pool) and `formation sweep`.
formation_add_test(sweep/sweep_test LIBS formation_sweep nlohmann_json::nlohmann_json)
add_dependencies(sweep_test formation)

# Docs that cannot drift: every figure README.md, models/README.md and docs/ quote from the tool
# is what build/formation prints now (scripts/docs_figures.py lists them; numbers within 1e-9
# relative, for LAPACK's last bits follow the CPU), and its twin shows that a changed figure, or a
# number off by 1e-6, fails that check.
# Debian's interpreter (the script needs only the standard library).
find_program(FORMATION_PYTHON3 python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME docs_figures
         COMMAND ${FORMATION_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/docs_figures.py --check
                 --build ${PROJECT_BINARY_DIR})
add_test(NAME docs_figures_catches_a_changed_figure
         COMMAND ${FORMATION_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/docs_figures.py --self-test
                 --build ${PROJECT_BINARY_DIR})
set_tests_properties(docs_figures docs_figures_catches_a_changed_figure PROPERTIES TIMEOUT 600)
set_tests_properties(docs_figures PROPERTIES COST 200)
# Every path the docs name exists (scripts/docs_paths.py); its twin shows a missing one fails.
add_test(NAME docs_paths COMMAND ${FORMATION_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/docs_paths.py)
add_test(NAME docs_paths_catches_a_missing_path
         COMMAND ${FORMATION_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/docs_paths.py --self-test)
# Every `build/formation CMD` synopsis in README.md names exactly the flags of CMD --help
# (scripts/docs_synopsis.py); its twin shows that a missing, misspelt or unknown flag fails.
add_test(NAME docs_synopsis
         COMMAND ${FORMATION_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/docs_synopsis.py
                 --build ${PROJECT_BINARY_DIR})
add_test(NAME docs_synopsis_catches_a_stale_synopsis
         COMMAND ${FORMATION_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/docs_synopsis.py --self-test
                 --build ${PROJECT_BINARY_DIR})

# Issue 28, kernel variants (label blas): OpenBLAS picks its kernels by CPU, so the last bits of
# LAPACK, CSDP and Ipopt arithmetic change from machine to machine. The fast analysis tests and
# the docs check's analysis figures run again with OPENBLAS_CORETYPE forced to kernels that are
# not the development machine's default (an AMD EPYC with AVX-512: Cooperlake). Haswell prints
# the docs' committed bits, Sandybridge others again. About 30 CPU-seconds per kernel; the long
# analyses (fleet-table's ring20 row, swarms) and the flights are left to the plain suite. A
# kernel whose instructions /proc/cpuinfo lacks is skipped; blas_threads_test's check fails if
# OpenBLAS ignores the forced name, and its twin forces a name it does not know.
set(FORMATION_BLAS_KERNELS "Haswell;Sandybridge" CACHE STRING
    "OpenBLAS kernels (OPENBLAS_CORETYPE) that the blas-labelled test variants force")
if(NOT FORMATION_SANITIZE AND FORMATION_BLAS_KERNELS)
  set(formation_cpuinfo "")
  if(EXISTS /proc/cpuinfo)
    file(READ /proc/cpuinfo formation_cpuinfo)
  endif()
  # gtest binary and filter (a whole binary is "*"); the filters leave out the slow cases.
  set(formation_blas_tests
      "sdp_test|*" "analyze_test|*" "closed_loop_test|*" "delay_margin_test|*"
      "small_gain_test|*" "delay_verdict_test|*" "blas_threads_test|*"
      "lmi_test|-TmaxTest.ChangeOfBasisDoesNotChangeTmax"
      "network_certificate_test|-*StructuredScalingCertifiesWhatTheUniformWorstCaseCannot"
      "gain_design_test|DesignNlpTest.*:GainDesignTest.DesignBeatsItsStartAndReportsTheCertifiedNumber:GainDesignTest.JsonHasTheDocumentedKeys")
  # The docs' figures from LAPACK and CSDP: 17-digit JSON eigenvalues, 4-digit T_max tables.
  set(formation_blas_figures
      default-analyze,lossy-analyze,paper-gains-analyze,long-rings,ring20-hand-picked)
  foreach(kernel ${FORMATION_BLAS_KERNELS})
    string(TOLOWER ${kernel} kernel_lower)
    set(needs "")
    if(kernel_lower MATCHES "^(haswell|zen)$")
      set(needs avx2)
    elseif(kernel_lower MATCHES "^(sandybridge)$")
      set(needs avx)
    elseif(kernel_lower MATCHES "^(skylakex|cooperlake)$")
      set(needs avx512f)
    endif()
    if(needs AND formation_cpuinfo AND NOT formation_cpuinfo MATCHES " ${needs} ")
      message(STATUS "OpenBLAS kernel ${kernel}: this CPU has no ${needs}, no blas_${kernel} tests")
      continue()
    endif()
    set(names "")
    foreach(entry ${formation_blas_tests})
      string(REPLACE "|" ";" entry "${entry}")
      list(GET entry 0 binary)
      list(GET entry 1 filter)
      add_test(NAME blas_${kernel}_${binary} COMMAND ${binary} --gtest_filter=${filter})
      list(APPEND names blas_${kernel}_${binary})
    endforeach()
    add_test(NAME blas_${kernel}_docs_figures
             COMMAND ${FORMATION_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/docs_figures.py --check
                     --figures ${formation_blas_figures} --build ${PROJECT_BINARY_DIR})
    list(APPEND names blas_${kernel}_docs_figures)
    set_tests_properties(${names} PROPERTIES ENVIRONMENT OPENBLAS_CORETYPE=${kernel}
                         LABELS blas TIMEOUT 300)
  endforeach()
  # Twin of the forced-kernel check: OpenBLAS runs its default on an unknown name, and it fails.
  add_test(NAME blas_unknown_kernel_is_seen COMMAND blas_threads_test
           --gtest_filter=BlasThreadsTest.RunsTheKernelThatOpenBlasCoreTypeForces)
  set_tests_properties(blas_unknown_kernel_is_seen PROPERTIES
                       ENVIRONMENT OPENBLAS_CORETYPE=NoSuchKernel LABELS blas WILL_FAIL TRUE)
endif()

# MuJoCo's own loader opens every shipped fleet with its <include file="drone.xml"/>
# (mujoco-testxml of libmujoco-samples: load, save, reload, compare). It exits 0 even when the
# load fails, so the test passes only on its comparison line and fails on any error. Twin: a
# copy of the pentagon without drone.xml beside it must fail.
find_program(FORMATION_MUJOCO_TESTXML mujoco-testxml)
if(FORMATION_MUJOCO_TESTXML)
  file(GLOB formation_shipped_fleets ${PROJECT_SOURCE_DIR}/models/*.xml)
  list(FILTER formation_shipped_fleets EXCLUDE REGEX "/drone\\.xml$")
  foreach(fleet ${formation_shipped_fleets})
    get_filename_component(name ${fleet} NAME_WE)
    add_test(NAME mujoco_testxml_${name} COMMAND ${FORMATION_MUJOCO_TESTXML} ${fleet}
             WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/models)
    # It saves to _tempfile_.xml in its working directory, shared by these tests: one at a time.
    set_tests_properties(mujoco_testxml_${name} PROPERTIES
                         PASS_REGULAR_EXPRESSION "Comparison of original and saved model"
                         FAIL_REGULAR_EXPRESSION "[Ee]rror"
                         RESOURCE_LOCK mujoco_testxml_models_folder)
  endforeach()
  set(twin_dir ${CMAKE_CURRENT_BINARY_DIR}/testxml_without_drone)
  file(COPY ${PROJECT_SOURCE_DIR}/models/pentagon5.xml DESTINATION ${twin_dir})
  add_test(NAME mujoco_testxml_needs_drone_xml
           COMMAND ${FORMATION_MUJOCO_TESTXML} ${twin_dir}/pentagon5.xml
           WORKING_DIRECTORY ${twin_dir})
  set_tests_properties(mujoco_testxml_needs_drone_xml PROPERTIES
                       PASS_REGULAR_EXPRESSION "Comparison of original and saved model"
                       FAIL_REGULAR_EXPRESSION "[Ee]rror" WILL_FAIL TRUE)
else()
  message(STATUS "mujoco-testxml not found (libmujoco-samples): shipped fleets not opened by it")
endif()

# Issue 13, the Python module (python/): one CTest per pytest file, with Debian's interpreter and
# the module as built (no ASan build has it: see the top CMakeLists.txt). No bytecode or pytest
# cache is written into the source tree; the tests write only into pytest's tmp_path.
if(TARGET formation_python)
  foreach(file test_module test_sweep test_dask test_stability_map)
    add_test(NAME python_${file}
             COMMAND ${FORMATION_PYTHON3} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/python/${file}.py
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(python_${file} PROPERTIES
      TIMEOUT 240 COST 30
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;FORMATION_SOURCE_DIR=${PROJECT_SOURCE_DIR};FORMATION_BINARY_DIR=${PROJECT_BINARY_DIR}")
  endforeach()
endif()

# Issue 26, `formation view` under Xvfb (tests/view/test_view.py): each test on a display of its
# own (Xvfb -displayfd), input by xdotool, pictures by X (xwd -root, read with ffmpeg), the flight
# judged by what the viewer writes and prints. Debian's xvfb, xdotool and x11-apps
# (scripts/setup.sh); without them the tests are not defined, and CMake says so.
find_program(FORMATION_XVFB Xvfb)
find_program(FORMATION_XDOTOOL xdotool)
find_program(FORMATION_XWD xwd)
if(FORMATION_XVFB AND FORMATION_XDOTOOL AND FORMATION_XWD)
  set(formation_view_tests
      the_window_shows_the_drones
      a_screen_without_the_viewer_fails_the_drone_check
      pause_stops_simulated_time_and_a_second_press_resumes_it
      a_ctrl_drag_pushes_the_drone_away_and_the_formation_recovers
      a_ctrl_drag_without_a_selection_pushes_nothing
      record_writes_an_mp4_of_one_frame_per_simulated_frame_time
      a_recording_closed_early_has_fewer_frames
      without_a_display_it_exits_2_naming_the_problem)
  foreach(name ${formation_view_tests})
    add_test(NAME view_${name}
             COMMAND ${FORMATION_PYTHON3} -m pytest -q -p no:cacheprovider
                     ${CMAKE_CURRENT_SOURCE_DIR}/view/test_view.py::test_${name}
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(view_${name} PROPERTIES
      TIMEOUT 180 COST 20
      ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;FORMATION_SOURCE_DIR=${PROJECT_SOURCE_DIR};FORMATION_BINARY_DIR=${PROJECT_BINARY_DIR}")
  endforeach()
  # The pushes fly 80 s twice (the viewer's and run's) around a second of real-time dragging:
  # about ten seconds each, with the long checks (scripts/long_tests.regex).
  set_tests_properties(view_a_ctrl_drag_pushes_the_drone_away_and_the_formation_recovers
                       view_a_ctrl_drag_without_a_selection_pushes_nothing PROPERTIES LABELS long)
else()
  message(STATUS "Xvfb, xdotool or xwd not found (scripts/setup.sh installs them): no view_ tests")
endif()
