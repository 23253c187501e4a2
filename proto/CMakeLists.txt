# The gRPC API (grasp.v1) and its codecs.
#
# clawplan::proto  the generated C++ messages and service stubs
# clawplan::api    the codecs between grasp.v1 and the geometry core
#                  (api/*.h), linked by the server and by the client
#                  library so that both sides mean the same thing
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)

add_library(clawplan_proto STATIC grasp/v1/grasp.proto google/rpc/status.proto
                                  google/rpc/error_details.proto)
target_link_libraries(clawplan_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_include_directories(clawplan_proto PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
protobuf_generate(TARGET clawplan_proto LANGUAGE cpp
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET clawplan_proto LANGUAGE grpc
                  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
                  PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>"
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
clawplan_exported_library(clawplan_proto proto)

add_library(clawplan_api STATIC
  api/plan_codec.cc
  api/request_codec.cc
  api/response_codec.cc
  api/tile_codec.cc
  api/status_codec.cc
)
target_include_directories(clawplan_api PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(clawplan_api PUBLIC clawplan_core clawplan_proto)
clawplan_exported_library(clawplan_api api)
