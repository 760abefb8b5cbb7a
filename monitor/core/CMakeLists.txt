# monitor/core: recording (the trace file of MODEL.md Appendix B). Pure: the standard library.
add_library(roadrig_monitor_core STATIC trace_writer.cc)
target_include_directories(roadrig_monitor_core PUBLIC ${ROADRIG_SOURCE_ROOT})
