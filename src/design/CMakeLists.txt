# Gain design: the certified-delay-margin NLP solved with Ipopt, re-certified by the analysis code.
add_library(formation_design STATIC
  decay_search.cc
  design_nlp.cc
  design_report.cc
  gain_design.cc
  ipopt_design.cc
  model_gains.cc
  mumps_gemm.cc
  random_search.cc
)
target_link_libraries(formation_design PUBLIC formation_analysis formation_core PkgConfig::IPOPT)
# mumps_gemm.cc: executables export dgemm_ so that MUMPS binds to it instead of the reference BLAS.
target_link_options(formation_design INTERFACE "LINKER:--export-dynamic-symbol=dgemm_")
