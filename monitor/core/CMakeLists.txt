# monitor/core: recording (trace.csv of MODEL.md Appendix B, inputs.csv, the completeness of
# step-numbered topics). Pure: the standard library.
add_library(roadrig_monitor_core STATIC csv_writer.cc trace_writer.cc inputs_file.cc step_stream.cc
  live_view.cc)
target_include_directories(roadrig_monitor_core PUBLIC ${ROADRIG_SOURCE_ROOT})
