# The wire-format codecs (proto/api) in process, without a server.
clawplan_add_test(request_codec_test api/request_codec_test.cc api/drop_non_finite_test.cc)
target_link_libraries(request_codec_test PRIVATE clawplan_api clawplan_test_wall_requests)
clawplan_add_test(status_codec_test api/status_codec_test.cc)
target_link_libraries(status_codec_test PRIVATE clawplan_api)
