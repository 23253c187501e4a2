# grasp_server: the grasp.v1.GraspPlanner gRPC service. clawplan_service
# holds everything but main(), so tests can link the pieces (config parsing,
# admission, the chunk protocol) directly. Headers: "server/NAME.h".
find_package(gRPC CONFIG REQUIRED)
find_package(spdlog REQUIRED)
# Prometheus metrics (--metrics-listen): Debian's prometheus-cpp-dev; its
# Exposer serves HTTP with civetweb, whose callbacks metrics_endpoint.cc sets.
find_package(prometheus-cpp CONFIG REQUIRED)
find_package(civetweb CONFIG REQUIRED)

add_library(clawplan_service STATIC
  admission_control.cc
  call_cancellation.cc
  call_log.cc
  log_line.cc
  grasp_server.cc
  grasp_service.cc
  metrics_endpoint.cc
  patch_analyzer.cc
  patch_assembler.cc
  server_config.cc
  server_credentials.cc
  service_metrics.cc
  shutdown_signal.cc
  token_auth.cc
)
target_include_directories(clawplan_service PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(clawplan_service
  PUBLIC clawplan_api clawplan_flags gRPC::grpc++ spdlog::spdlog Threads::Threads
  PRIVATE gRPC::grpc++_reflection prometheus-cpp::pull prometheus-cpp::core civetweb::civetweb-cpp)
target_compile_definitions(clawplan_service PRIVATE CLAWPLAN_VERSION="${PROJECT_VERSION}")

add_executable(grasp_server grasp_server_main.cc)
target_link_libraries(grasp_server PRIVATE clawplan_service)
