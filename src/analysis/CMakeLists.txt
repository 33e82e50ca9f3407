# Stability analysis (LMIs with CSDP, exact delay margin) and gain design (Ipopt).

# CSDP 6.2 (Debian libsdp-dev): <csdp/declarations.h> and libsdp.a, calling the system
# BLAS/LAPACK (libblas.so.3 / liblapack.so.3: OpenBLAS, selected by scripts/setup.sh; one thread,
# blas_threads.h). We link a private copy of the archive whose user_exit() hook is renamed to ours
# (sdp.cc; the archive's no-op is weakened). Nothing else in the process sees that name.
# The archive is not built with -fPIC, yet links into the Python module (a shared object): its
# only two position-dependent references are made local to it, stdout (renamed to a hidden
# pointer defined in sdp.cc) and mycompare (a qsort comparator used only where it is defined).
find_path(CSDP_INCLUDE_DIR csdp/declarations.h REQUIRED)
find_library(CSDP_STATIC_LIBRARY NAMES libsdp.a REQUIRED)
find_package(LAPACK REQUIRED)
if(NOT CMAKE_OBJCOPY)
  find_program(CMAKE_OBJCOPY objcopy REQUIRED)
endif()

set(csdp_private_archive ${CMAKE_CURRENT_BINARY_DIR}/libformation_csdp.a)
add_custom_command(
  OUTPUT ${csdp_private_archive}
  COMMAND ${CMAKE_OBJCOPY} --redefine-sym=user_exit=formation_csdp_user_exit
          --redefine-sym=stdout=formation_csdp_stdout ${CSDP_STATIC_LIBRARY}
          ${csdp_private_archive}.tmp
  COMMAND ${CMAKE_OBJCOPY} --weaken-symbol=formation_csdp_user_exit --localize-symbol=mycompare
          ${csdp_private_archive}.tmp ${csdp_private_archive}
  COMMAND ${CMAKE_COMMAND} -E rm -f ${csdp_private_archive}.tmp
  DEPENDS ${CSDP_STATIC_LIBRARY}
  COMMENT "Private copy of CSDP with our user_exit hook"
  VERBATIM)
add_custom_target(formation_csdp_archive DEPENDS ${csdp_private_archive})

add_library(formation_csdp STATIC IMPORTED GLOBAL)
set_target_properties(formation_csdp PROPERTIES
  IMPORTED_LOCATION ${csdp_private_archive}
  INTERFACE_LINK_LIBRARIES "LAPACK::LAPACK;m")
add_dependencies(formation_csdp formation_csdp_archive)

add_library(formation_analysis STATIC
  analysis_report.cc
  analyze.cc
  analyze_request.cc
  schedule_analysis.cc
  blas_threads.cc
  delay_margin.cc
  dense_eigen.cc
  eigen_solvers.cc
  delay_system.cc
  delay_verdict.cc
  network_certificate.cc
  lmi.cc
  sdp.cc
  small_gain.cc
  switching_lmi.cc
  tmax.cc
)
target_include_directories(formation_analysis PRIVATE ${CSDP_INCLUDE_DIR})
target_precompile_headers(formation_analysis PRIVATE <Eigen/Dense> <nlohmann/json.hpp> <string>
                          <vector>)
target_link_libraries(formation_analysis
  PUBLIC formation_core Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE formation_csdp LAPACK::LAPACK ${CMAKE_DL_LIBS})
