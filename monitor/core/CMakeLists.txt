# monitor/core: the text of the recordings (trace.csv of docs/model.md Appendix B, inputs.csv: rows
# formatted in %.17g, lines parsed), the completeness of step-numbered topics and the live view's
# line. Pure: the standard library; the files are monitor/recording's.
add_library(roadrig_monitor_core STATIC csv_format.cc trace_format.cc inputs_format.cc
  step_stream.cc live_view.cc)
target_include_directories(roadrig_monitor_core PUBLIC ${ROADRIG_SOURCE_ROOT})
roadrig_pure_core(roadrig_monitor_core ${CMAKE_CURRENT_SOURCE_DIR})
