# tools/report: ss2d-report, the latency report (Python 3, standard library
# only) over decision traces (ss2d-brain --decision_trace) and proxy stats
# (ss2d-agent --stats_file). Copied next to the binaries; its test is
# tests/serving/report_tool_test.py.
configure_file(${CMAKE_CURRENT_SOURCE_DIR}/ss2d-report
               ${CMAKE_RUNTIME_OUTPUT_DIRECTORY}/ss2d-report COPYONLY)
