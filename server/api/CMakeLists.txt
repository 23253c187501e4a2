# clawplan_api: the wire format (grasp.v1) <-> the geometry core. Linked by
# the server and by the client library, so both sides mean the same thing.
add_library(clawplan_api STATIC
  plan_codec.cc
  request_codec.cc
  response_codec.cc
  tile_codec.cc
  status_codec.cc
)
target_include_directories(clawplan_api PUBLIC ${PROJECT_SOURCE_DIR}/server)
target_link_libraries(clawplan_api PUBLIC clawplan_core clawplan_proto)
