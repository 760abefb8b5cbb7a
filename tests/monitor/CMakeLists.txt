roadrig_test(monitor_step_stream_test step_stream_test.cc)
roadrig_test(monitor_csv_format_test csv_format_test.cc)
# monitor/recording: inputs.csv on disk.
roadrig_test(monitor_inputs_file_test inputs_file_test.cc)
roadrig_test(monitor_live_view_test live_view_test.cc)
roadrig_test(monitor_records_test records_test.cc)
target_link_libraries(monitor_records_test PRIVATE roadrig_monitor_node)
