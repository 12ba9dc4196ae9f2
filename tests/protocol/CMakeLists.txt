# tests/protocol: the S-expression reader, the server message parser and the
# command writer, against the recorded transcripts in tests/data.
ss2d_test(protocol_sexp_test SRCS sexp_test.cc DEPS ss2d_protocol LABELS protocol)
ss2d_test(protocol_server_message_parser_test
  SRCS server_message_parser_test.cc transcript_parse_test.cc
  DEPS ss2d_protocol LABELS protocol)
ss2d_test(protocol_command_writer_test SRCS command_writer_test.cc DEPS ss2d_protocol LABELS protocol)
ss2d_test(protocol_malformed_input_test SRCS malformed_input_test.cc DEPS ss2d_protocol LABELS protocol)
ss2d_test(coach_session_test SRCS coach_session_test.cc fatigue_tracker_test.cc DEPS ss2d_coach
          LABELS protocol)
