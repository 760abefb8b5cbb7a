# report: figures of a trace (gnuplot scripts as text), the paper report (figures, tables and
# the verdicts of the paper's claims), the paper's claims read from report/paper_claims.yaml,
# and running gnuplot.
add_library(roadrig_report STATIC
  paper_report.cc paper_claims.cc trace_plot.cc gnuplot_text.cc gnuplot.cc)
target_include_directories(roadrig_report PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_report PUBLIC roadrig_sim roadrig_plant_config)
