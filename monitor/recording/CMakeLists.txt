# monitor/recording: the recordings on disk (trace.csv of docs/model.md Appendix B, inputs.csv): the
# files opened, written, flushed and read around the text of monitor/core. Used by sim/ (roadrig
# run, roadrig replay) and by the monitor process.
add_library(roadrig_recording STATIC csv_file.cc inputs_file.cc)
target_include_directories(roadrig_recording PUBLIC ${ROADRIG_SOURCE_ROOT})
target_link_libraries(roadrig_recording PUBLIC roadrig_monitor_core)
