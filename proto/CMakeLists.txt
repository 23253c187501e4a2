# The gRPC API: generated C++ messages and service stubs (grasp.v1).
find_package(Protobuf REQUIRED)
find_package(gRPC CONFIG REQUIRED)

add_library(clawplan_proto STATIC grasp/v1/grasp.proto)
target_link_libraries(clawplan_proto PUBLIC protobuf::libprotobuf gRPC::grpc++)
target_include_directories(clawplan_proto PUBLIC ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET clawplan_proto LANGUAGE cpp
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
protobuf_generate(TARGET clawplan_proto LANGUAGE grpc
                  GENERATE_EXTENSIONS .grpc.pb.h .grpc.pb.cc
                  PLUGIN "protoc-gen-grpc=$<TARGET_FILE:gRPC::grpc_cpp_plugin>"
                  IMPORT_DIRS ${CMAKE_CURRENT_SOURCE_DIR}
                  PROTOC_OUT_DIR ${CMAKE_CURRENT_BINARY_DIR})
