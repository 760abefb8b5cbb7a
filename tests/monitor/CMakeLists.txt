roadrig_test(monitor_step_stream_test core/step_stream_test.cc)
roadrig_test(monitor_csv_format_test core/csv_format_test.cc)
# monitor/recording: inputs.csv on disk.
roadrig_test(monitor_inputs_file_test recording/inputs_file_test.cc)
roadrig_test(monitor_live_view_test core/live_view_test.cc)
roadrig_test(monitor_records_test node/records_test.cc)
target_link_libraries(monitor_records_test PRIVATE roadrig_monitor_node)
