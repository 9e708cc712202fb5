# What users read: reports and figures (gnuplot, run as a program), metrics
# tables, torque spectra (FFTW), and the regression checks of recorded costs.
add_library(twbmr_report report.cc figures.cc paper_claims.cc on_robot.cc fronts.cc compare_figure.cc search_section.cc gnuplot.cc identify_report.cc metrics_table.cc robustness_report.cc
  spectrum.cc)
add_library(twbmr::report ALIAS twbmr_report)
target_link_libraries(twbmr_report PUBLIC twbmr::verify twbmr::identify twbmr::io twbmr::batch PRIVATE fmt::fmt PkgConfig::FFTW3)
twbmr_target_defaults(twbmr_report)
