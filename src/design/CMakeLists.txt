# Gain design: the certified-delay-margin NLP solved with Ipopt, re-certified by the analysis code.
add_library(formation_design STATIC
  decay_search.cc
  design_request.cc
  design_nlp.cc
  design_report.cc
  gain_design.cc
  ipopt_design.cc
  model_gains.cc
  nelder_mead.cc
  random_search.cc
)
target_link_libraries(formation_design PUBLIC formation_analysis formation_core PkgConfig::IPOPT)
target_precompile_headers(formation_design REUSE_FROM formation_analysis)
