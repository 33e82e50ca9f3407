# Stability analysis (LMIs with CSDP, exact delay margin) and gain design (Ipopt).

# CSDP 6.2 (Debian libsdp-dev): <csdp/declarations.h> and libsdp.a. We link a private copy of
# the archive whose BLAS/LAPACK references (Debian's default BLAS is the slow reference one) are
# renamed to Eigen implementations in csdp_blas.cc, and whose user_exit() hook is renamed to ours
# (sdp.cc; the archive's no-op is weakened). Nothing else in the process sees these names.
find_path(CSDP_INCLUDE_DIR csdp/declarations.h REQUIRED)
find_library(CSDP_STATIC_LIBRARY NAMES libsdp.a REQUIRED)
if(NOT CMAKE_OBJCOPY)
  find_program(CMAKE_OBJCOPY objcopy REQUIRED)
endif()

set(csdp_symbols_file ${CMAKE_CURRENT_BINARY_DIR}/csdp_symbols.txt)
set(csdp_symbols "")
foreach(symbol dasum_ ddot_ dgemm_ dgemv_ dnrm2_ dpotrf_ dpotrs_ dtrtri_ idamax_ user_exit)
  string(APPEND csdp_symbols "${symbol} formation_csdp_${symbol}\n")
endforeach()
file(WRITE ${csdp_symbols_file}.in "${csdp_symbols}")
configure_file(${csdp_symbols_file}.in ${csdp_symbols_file} COPYONLY)

set(csdp_private_archive ${CMAKE_CURRENT_BINARY_DIR}/libformation_csdp.a)
add_custom_command(
  OUTPUT ${csdp_private_archive}
  COMMAND ${CMAKE_OBJCOPY} --redefine-syms=${csdp_symbols_file} ${CSDP_STATIC_LIBRARY}
          ${csdp_private_archive}.tmp
  COMMAND ${CMAKE_OBJCOPY} --weaken-symbol=formation_csdp_user_exit ${csdp_private_archive}.tmp
          ${csdp_private_archive}
  COMMAND ${CMAKE_COMMAND} -E rm -f ${csdp_private_archive}.tmp
  DEPENDS ${CSDP_STATIC_LIBRARY} ${csdp_symbols_file}
  COMMENT "Private copy of CSDP calling Eigen for BLAS/LAPACK"
  VERBATIM)
add_custom_target(formation_csdp_archive DEPENDS ${csdp_private_archive})

add_library(formation_csdp_blas STATIC csdp_blas.cc)
target_link_libraries(formation_csdp_blas PUBLIC Eigen3::Eigen)

add_library(formation_csdp STATIC IMPORTED GLOBAL)
set_target_properties(formation_csdp PROPERTIES
  IMPORTED_LOCATION ${csdp_private_archive}
  INTERFACE_LINK_LIBRARIES "formation_csdp_blas;m")
add_dependencies(formation_csdp formation_csdp_archive)

add_library(formation_analysis STATIC
  analysis_report.cc
  analyze.cc
  delay_margin.cc
  delay_system.cc
  delay_verdict.cc
  lmi.cc
  sdp.cc
  tmax.cc
)
target_include_directories(formation_analysis PRIVATE ${CSDP_INCLUDE_DIR})
target_link_libraries(formation_analysis
  PUBLIC formation_core Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE formation_csdp)
